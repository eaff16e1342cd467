// The panel's whole configuration as one JSON-serialisable value, and the `Panel` interface the
// platform layer (URL, autosave, project files, custom element) builds on. Everything here is
// plain data: numbers in the core's internal daN–cm–s units, strings, arrays, records — no
// functions, no class instances, no Float64Arrays — so `JSON.parse(JSON.stringify(s))` is `s`.
//
// Validation of a state coming from outside (URL, file) is the caller's job (the platform layer);
// `Panel.setState` trusts its argument's shape but the core still checks every value and shows
// its message next to the field when one is out of range.
import type {
  BlockKind,
  CriticalFrequencyDef,
  LawKind,
  ModelKind as CoreModelKind,
  Placement,
  ResponseTimeDef,
  SignalKind,
  Structure,
  UnitSystem,
} from './core';
import type { ThemeChoice } from './plots/theme';

// Every choice below is the core's vocabulary (generated from crate/src/catalogue.rs and the
// enums it lists); panelSchema.ts checks states against the same catalogue at run time.

/** Which system the panel shows (`catalogue().models`). */
export type ModelKind = CoreModelKind;

/** Display unit system; values in the state are always internal (daN–cm–s). */
export type UnitSystemKey = UnitSystem;

/** Where a block of the chain sits. */
export type BlockPath = 'forward' | 'parallel' | 'feedback';

/** One block of the user's chain (a catalogue `kind` such as `"pt1"`, values by key). */
export interface BlockEntry {
  kind: BlockKind;
  params: Record<string, number>;
  path: BlockPath;
}

/** The typed transfer function (coefficient text as the user typed it, highest power first). */
export interface TfText {
  num: string;
  den: string;
  /** Dead time as typed (s); absent: none. */
  delay?: string;
}

/** Control law names: the core's `LawKind` keys (see `catalogue().laws`), or `'none'`. */
export type ControlLaw = 'none' | LawKind;

/** Controller and corrections (the core's `LoopRequest`); gains by the law's parameter keys. */
export interface ControllerState {
  law: ControlLaw;
  /** Gains by key (e.g. `{"K_P": 1}`); unit depends on the loop. */
  gains: Record<string, number>;
  /** Mechanical damper correction: a viscous damper to the frame (daN·s/cm), 0 = none. */
  damper: number;
  /** Loss-flow correction: the smallest damping ratio ζ_min of the precision field the
   *  correction of a_m / b_m aims at (0 = the panel's default 0.3). */
  lossFlow: number;
  /** Where the derivative terms act (default `'forward'`, on the error). */
  placement?: Placement;
}

/** Open loop, or the unity negative feedback loop around controller · plant. */
export type LoopMode = Structure;

/** Command (input) signal, in the driven model's unit (LPM: flow cm³/s; LHMPD: current A). */
export interface CommandState {
  kind: SignalKind;
  base: number;
  amplitude: number;
  /** s */
  t_start: number;
  /** ramp, s */
  rise_time: number;
  /** pulse, s */
  width: number;
  /** cycle, s */
  stroke_time: number;
  /** cycle, s */
  dwell: number;
  /** cycle, s */
  return_time: number;
  /** Simulation horizon, s; 0 = automatic. */
  t_end: number;
}

/** Plot and table views that can be shown. */
export type ViewKey = 'time' | 'bode' | 'nyquist' | 'roots' | 'figures' | 'sweep';

/** Secondary work that opens in a drawer beside the plots (the platform adds `measured` and
 *  `exercise` on the page of its own). */
export type DrawerKey = (typeof DRAWERS)[number];

/** Every drawer a state can open, in the order of the panel's tabs. */
export const DRAWERS = ['figures', 'sweep', 'optimise', 'measured', 'exercise'] as const;

/** How the views are arranged on the front panel; their order is the order of `views`. */
export interface Arrangement {
  /** Views folded to their title bar (the others share the space). */
  collapsed: ViewKey[];
  /** The view that fills the whole plot area, or null. */
  maximised: ViewKey | null;
  /** The drawer open beside the plots, or null. */
  drawer: DrawerKey | null;
  /** Whether the time plots mark their figures (rise band, settling band, overshoot peak, t_r). */
  marks: boolean;
}

/** The arrangement of a state without one (every link and file from before it existed). */
export function defaultArrangement(): Arrangement {
  return { collapsed: [], maximised: null, drawer: null, marks: true };
}

/** One swept parameter and its values (internal units). */
export interface SweepEntry {
  key: string;
  values: number[];
}

/** The design part of a state: what a pinned reference stores. */
export interface DesignState {
  model: ModelKind;
  /** Model parameters by key (internal units); missing keys take the study's values. */
  params: Record<string, number>;
  /** LHMPD operating spool current for the linearisation (A); absent: the profile's operating
   *  current, the core's (`ModelProfile.operating_current`). */
  current?: number;
  blocks: BlockEntry[];
  tf: TfText;
  controller: ControllerState;
  loop: LoopMode;
  command: CommandState;
}

/** The whole panel configuration. */
export interface PanelState extends DesignState {
  /** Schema version of this shape. */
  version: 1;
  units: UnitSystemKey;
  /** Views shown, in order. */
  views: ViewKey[];
  /** Parameters to sweep for families and the influence table. */
  sweep: SweepEntry[];
  /** Whether the swept families are overlaid on the plots. */
  sweepOn: boolean;
  /** Pinned reference design overlaid dashed, or null. */
  reference: DesignState | null;
  /** Colour theme; `'auto'` follows prefers-color-scheme. */
  theme: ThemeChoice;
  /** Figure definitions chosen on the panel (optional: absent means the core's defaults). */
  definitions?: FigureChoice;
  /** Collapsed and maximised views, the open drawer, the time plots' marks (optional: absent
   *  means `defaultArrangement()`, so links and files from before it open as they were). */
  arrangement?: Arrangement;
  /** Language of the UI, a code of `LANGUAGES` (www/src/i18n/); a state saved without one
   *  (older links and files) opens in English, a first visit in the browser's language. */
  lang: string;
}

/** The figure definitions a user can choose (fractions, not %). */
export interface FigureChoice {
  /** t_r: settling into ±band, rise from 10 % to 90 %, or first reach of 95 %. */
  responseTime: ResponseTimeDef['kind'];
  /** Band of the settling-based t_r (fraction, default 0.05). */
  responseBand: number;
  /** Band of the settling time t_s (fraction, default 0.02). */
  settlingBand: number;
  /** ν_c: phase crossover (−180°) or −3 dB bandwidth. */
  criticalFrequency: CriticalFrequencyDef;
}

/** The study's sweep values (A 60/70/80 cm², V 500/700/1000 cm³, m 0.1/0.35/0.6 daN·s²/cm). */
export const STUDY_SWEEP: SweepEntry[] = [
  { key: 'A', values: [60, 70, 80] },
  { key: 'V', values: [500, 700, 1000] },
  { key: 'm', values: [0.1, 0.35, 0.6] },
];

/** A fresh default state: the study's pneumatic motor, a 50 cm³/s flow step, open loop. */
export function defaultPanelState(): PanelState {
  return {
    version: 1,
    model: 'lpm',
    params: {},
    blocks: [
      { kind: 'pt2', params: {}, path: 'forward' },
    ],
    tf: { num: '1', den: '1 2 1' },
    controller: { law: 'none', gains: { K_P: 1 }, damper: 0, lossFlow: 0 },
    loop: 'open',
    command: {
      kind: 'step',
      base: 0,
      amplitude: 50,
      t_start: 0,
      rise_time: 1,
      width: 1,
      stroke_time: 2,
      dwell: 0,
      return_time: 2,
      t_end: 0,
    },
    units: 'dancms',
    views: ['time', 'bode', 'nyquist', 'roots', 'figures', 'sweep'],
    sweep: STUDY_SWEEP.map((e) => ({ key: e.key, values: [...e.values] })),
    sweepOn: false,
    reference: null,
    theme: 'auto',
    lang: 'en',
  };
}

/** The mounted instrument. */
export interface Panel {
  /** A deep copy of the current configuration. */
  getState(): PanelState;
  /** Replace the configuration (already validated by the caller) and recompute. */
  setState(s: PanelState): void;
  /** Called after every user change (coalesced to at most one call per frame). */
  onChange(cb: (s: PanelState) => void): void;
  /** Add secondary work as a drawer beside the plots, opened from the panel's tab bar (`wide`:
   *  half the width, for work with its own plots and tables). */
  addDrawer(key: DrawerKey, label: string, content: HTMLElement, wide?: boolean): void;
}

/**
 * `mountPanel(root, initial?)` is exported by `www/src/panel.ts` with the signature below: it
 * returns at once (the WebAssembly core loads in the background; the state is usable before the
 * first draw), merges `initial` over `defaultPanelState()`, and renders into `root`.
 */
export type MountPanel = (root: HTMLElement, initial?: Partial<PanelState>) => Panel;
