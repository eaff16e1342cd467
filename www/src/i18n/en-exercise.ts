// The English messages of exercises (the student's view, the exercise page, the custom element
// and the teacher's exercise maker), kept out of the first screen's catalogue (en.ts): the
// modules that show them import this file, which adds them to English. Other languages have
// them in their one file, like every other key.
import { addEnglish } from '.';

export const enExercise = {
  // exercises (their own text — title, statement, goals, hints — is the author's)
  'exercise.range': 'In this exercise: {lower} … {upper} (daN–cm–s)',
  'exercise.between': 'in [{low}; {high}]{tolerance}',
  'exercise.met': 'met',
  'exercise.notMet': 'not met',
  'exercise.unreachable': 'the exercise {url} could not be loaded (HTTP {status})',
  'exercise.failed': 'Exercise: {message}',
  'exercise.unusable': 'This exercise cannot be used: {message}',
  'exercise.check': 'Check',
  'exercise.reset': 'Start again',
  'exercise.goals': 'Goals',
  'exercise.progressUnreadable': 'The saved progress could not be read ({message}); the exercise starts from its design.',
  'exercise.hint': 'Hint: {text}',
  'exercise.checks.one': '{n} check',
  'exercise.checks.other': '{n} checks',
  'exercise.solved': 'Solved.',
  'exercise.thisDesign': 'This design:',
  'exercise.noFile': "Exercise: give the exercise file as ?exercise=exercises/NAME.json (and the course page's origin as &parent=https://…).",
  // the teacher's exercise maker
  'author.studyFigure': 'study figure: {name}',
  'author.loopFigure': 'loop figure: {name}',
  'author.stable': 'closed loop stable',
  'author.field': 'every pole in the precision field ζ ≥ {zeta}',
  'author.open': 'Make an exercise from this design',
  'author.form': 'Make an exercise',
  'author.defaultTitle': 'An exercise',
  'author.defaultStatement': 'Change the free parameters so that every goal is met.',
  'author.addGoal': 'Add goal',
  'author.copied': 'Copied text',
  'author.now': 'now: {value}',
  'author.hint': 'The design on screen is the starting design. Tick the parameters the student may change; every other one is locked.',
  'author.id': 'id',
  'author.title': 'title',
  'author.statement': 'statement',
  'author.free': 'Free parameters',
  'author.attain': 'Check attainability',
  'author.alreadyMet': 'The starting design already meets every goal: the exercise asks nothing.',
  'author.attainable': 'Attainable within the free ranges.',
  'author.notAttainable': 'Not attainable: the best design found still misses {goals}.',
  'author.theGoals': 'the goals',
  'author.preview': 'Preview as a student',
  'author.copyElement': 'Copy <servodyn-panel> line',
  'author.copyIframe': 'Copy <iframe> line',
  'author.download': 'Download exercise file',
  'author.goalFigure': 'figure of the goal',
  'author.goalSide': 'bound of the goal (at most, at least)',
  'author.goalValue': 'limit of the goal',
} satisfies Record<string, string>;

addEnglish(enExercise);
