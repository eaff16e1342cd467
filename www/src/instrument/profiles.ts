// The model profiles of the core's catalogue: what each kind of design is built from (parameter
// sliders, block chain, typed coefficients), its command input and which corrections apply.
// The panel asks a design's profile instead of asking which model it shows.
import type { Catalogue, ModelProfile } from '../core';

/** The profile that shows a drive model's linear design (`drive`: a loop request's
 *  `plant.model`, `lpm` or `lhmpd`): the first in the menu's order with that drive. */
export function profileOfDrive(catalogue: Catalogue, drive: string): ModelProfile {
  const profile = catalogue.models.find((m) => m.drive === drive && !m.nonlinear);
  if (!profile) throw new Error(`the core's catalogue has no profile for the drive ${drive}`);
  return profile;
}

/** The profile of the model `kind` (a state's `model`). */
export function profileOf(catalogue: Catalogue, kind: string): ModelProfile {
  const profile = catalogue.models.find((m) => m.kind === kind) ?? catalogue.models[0];
  if (!profile) throw new Error("the core's catalogue lists no model");
  return profile;
}
