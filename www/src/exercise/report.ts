// Reporting to the host page: DOM events from <servodyn-panel exercise="…"> and, from an
// iframe, the same records posted to the parent window — only to the origin the page declared
// (`parent=` in the frame's URL), never to '*'. servodyn itself sends nothing anywhere.
import type { Checklist } from '../core';

/** The record of an attempt or a solution (docs/exercises.md, "Events"). */
export interface ExerciseReport {
  /** `servodyn-attempt` or `servodyn-solved`. */
  type: 'servodyn-attempt' | 'servodyn-solved';
  id: string;
  fingerprint: string;
  attempt: number;
  solved: boolean;
  goals: { label: string; symbol: string; unit: string; value: number | null; met: boolean }[];
  /** The free parameters' values of the design checked (internal units), by design key. */
  values: Record<string, number>;
}

/** Build the record of a check. */
export function reportOf(type: ExerciseReport['type'], c: Checklist, attempt: number, values: Record<string, number>): ExerciseReport {
  return {
    type,
    id: c.id,
    fingerprint: c.fingerprint,
    attempt,
    solved: c.solved,
    goals: c.goals.map((g) => ({ label: g.label, symbol: g.symbol, unit: g.unit, value: g.value, met: g.met })),
    values,
  };
}

/** Where reports go. */
export type Reporter = (r: ExerciseReport) => void;

/** Fire the report as a DOM event on `target` (bubbling out of the element's shadow root). */
export function domReporter(target: EventTarget): Reporter {
  return (r) => target.dispatchEvent(new CustomEvent(r.type, { detail: r, bubbles: true, composed: true }));
}

/** Post the report to the parent window at `origin` (a frame without a valid `parent` origin
 *  reports nothing: the message would go to an unknown page). */
export function frameReporter(origin: string | null): Reporter | null {
  if (!origin || window.parent === window) return null;
  let target: string;
  try {
    target = new URL(origin).origin;
  } catch {
    return null;
  }
  if (target === 'null') return null;
  return (r) => window.parent.postMessage({ source: 'servodyn', ...r }, target);
}
