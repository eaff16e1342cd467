// Curves on their own x grids (the live design, a swept family's members, a reference, a
// measured record) aligned on one x column for uPlot, by a merge of the ascending grids:
// uPlot.join builds a Set of every x, sorts it and looks each sample up in a Map, which for a
// family of four 1001-sample curves takes milliseconds — in every frame of a slider's drag.
import uPlot from 'uplot';

/** One curve: its x grid and its samples there. */
export type XyTable = [ArrayLike<number>, ArrayLike<number>];

const ascending = (x: ArrayLike<number>): boolean => {
  for (let i = 1; i < x.length; i++) if (!((x[i] as number) >= (x[i - 1] as number))) return false;
  return true;
};

/** What `uPlot.join(tables)` returns — the union of the x values, ascending, and each curve's
 *  samples at its own x (`undefined` at the others; a later sample at a repeated x wins) — by
 *  one k-way merge when every x grid is ascending, else by uPlot.join itself. */
export function joinCurves(tables: readonly XyTable[]): uPlot.AlignedData {
  const first = tables[0];
  const sameX = first !== undefined && tables.every(([x]) => x === first[0]);
  if (sameX || !tables.every(([x]) => ascending(x))) return uPlot.join(tables.map(([x, y]) => [x as number[], y as number[]]));
  const k = tables.length;
  const xs = tables.map(([x]) => x);
  const heads = new Array<number>(k).fill(0);
  const slots = xs.map((x) => new Array<number>(x.length));
  const union: number[] = [];
  for (;;) {
    let next = Infinity;
    let any = false;
    for (let j = 0; j < k; j++) {
      const x = xs[j] as ArrayLike<number>;
      const i = heads[j] as number;
      if (i < x.length) {
        any = true;
        if ((x[i] as number) < next) next = x[i] as number;
      }
    }
    if (!any) break;
    const slot = union.length;
    union.push(next);
    for (let j = 0; j < k; j++) {
      const x = xs[j] as ArrayLike<number>;
      const at = slots[j] as number[];
      let i = heads[j] as number;
      while (i < x.length && x[i] === next) at[i++] = slot;
      heads[j] = i;
    }
  }
  const columns = tables.map(([, y], j) => {
    const out = new Array<number | undefined>(union.length).fill(undefined);
    const at = slots[j] as number[];
    for (let i = 0; i < Math.min(y.length, at.length); i++) out[at[i] as number] = y[i] as number;
    return out;
  });
  return [union, ...columns] as uPlot.AlignedData;
}
