// The example course page (course.html): lists the attempts and solutions its embedded
// exercises report, as a host page or an LMS plug-in would record them (docs/exercises.md).
import { el } from './dom';
import type { ExerciseReport } from './exercise/report';

const book = document.getElementById('gradebook');
const record = (e: Event): void => {
  const r = (e as CustomEvent<ExerciseReport>).detail;
  const met = r.goals.filter((g) => g.met).length;
  book?.append(el('li', { 'data-type': r.type, 'data-exercise': r.id, 'data-solved': r.solved },
    `${r.type === 'servodyn-solved' ? 'solved' : 'attempt'} ${r.id} #${r.attempt}: ${met}/${r.goals.length} goals met`));
};
document.addEventListener('servodyn-attempt', record);
document.addEventListener('servodyn-solved', record);
