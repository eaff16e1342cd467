// Messages between the measured-data view and its worker (worker.ts). The worker owns the slow
// work: streaming a file through the core's CsvImport, and least-squares fits.
import type { ColumnMapping, FitProblem, FitReport, ImportedTable, ImportOptions, TimeWindow } from '../core';

/** Page → worker. `id` pairs a request with its answers. */
export type Request =
  | { id: number; kind: 'import'; file: Blob; options: ImportOptions }
  | {
      id: number;
      kind: 'fit';
      table: ImportedTable;
      mapping: ColumnMapping;
      window: TimeWindow;
      problem: FitProblem;
    };

/** A fit's progress as it crosses (best_x as a plain array). */
export interface FitStep {
  iteration: number;
  evaluations: number;
  best_x: number[];
  best_value: number;
}

/** Worker → page. */
export type Reply =
  | { id: number; kind: 'import-progress'; bytes: number; rows: number; total: number }
  | { id: number; kind: 'imported'; table: ImportedTable; bytes: number; ms: number }
  | { id: number; kind: 'fit-progress'; step: FitStep }
  | { id: number; kind: 'fitted'; report: FitReport }
  | { id: number; kind: 'error'; message: string };
