// The student's progress on one exercise, autosaved in the browser's storage under the
// exercise's id: checks made, seconds spent, whether it was solved, the last design. Nothing is
// sent anywhere; a host page learns of attempts only through the element's events.
import type { PanelState } from '../panelState';

/** What is kept per exercise. */
export interface ExerciseProgress {
  version: 1;
  /** The exercise's fingerprint: progress on an edited exercise starts afresh. */
  fingerprint: string;
  attempts: number;
  seconds: number;
  solved: boolean;
  state: PanelState | null;
}

const key = (id: string): string => `servodyn-exercise:${id}`;

/** The saved progress of exercise `id`, or a fresh one (storage missing, unreadable or stale). */
export function loadProgress(id: string, fingerprint: string): ExerciseProgress {
  const fresh: ExerciseProgress = { version: 1, fingerprint, attempts: 0, seconds: 0, solved: false, state: null };
  try {
    const text = window.localStorage.getItem(key(id));
    if (!text) return fresh;
    const p = JSON.parse(text) as Partial<ExerciseProgress>;
    if (p.version !== 1 || p.fingerprint !== fingerprint) return fresh;
    return {
      ...fresh,
      attempts: Number.isInteger(p.attempts) && (p.attempts ?? -1) >= 0 ? (p.attempts as number) : 0,
      seconds: Number.isFinite(p.seconds) && (p.seconds ?? -1) >= 0 ? (p.seconds as number) : 0,
      solved: p.solved === true,
      state: typeof p.state === 'object' && p.state !== null ? p.state : null,
    };
  } catch {
    return fresh;
  }
}

/** Save `p` (silently skipped where storage is unavailable, e.g. a sandboxed frame). */
export function saveProgress(id: string, p: ExerciseProgress): void {
  try {
    window.localStorage.setItem(key(id), JSON.stringify(p));
  } catch {
    // No storage: the exercise still works, without autosave.
  }
}
