#!/usr/bin/env bash
# Build the two WebAssembly modules with their JS glue and .d.ts (README, "Weight and load time"):
# - www/pkg/: the first screen's module, without the `lab` feature (no CSV import, fit or
#   optimiser, measured data), Cargo profile `web-small` (opt-level "z"), then wasm-opt -Oz
#   with small one-caller inlining (below);
# - www/pkg-lab/: the full module, fetched on first use (the optimiser's worker) or once the
#   first figures are on screen and the page is idle (the measured-data view and its worker),
#   profile `release` (opt-level 3), then wasm-opt -O3;
# - www/pkg/catalogue.json: the core's catalogue, which the pages import (scripts/write-catalogue.mjs).
# Both without names, producers or feature sections (what a browser never reads).
# wasm-opt comes from the npm package binaryen.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
command -v wasm-opt >/dev/null || die "wasm-opt is missing: run scripts/setup.sh (npm package binaryen)"
# What rustc's wasm32 target emits (wasm-bindgen drops the section that would let wasm-opt detect it).
FEATURES=(--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals
  --enable-reference-types --enable-multivalue)

# build OUT_DIR PROFILE "WASM_OPT_ARGS" [CARGO_ARGS...]
build() {
  local out="$1" profile="$2" opt_args="$3"
  shift 3
  wasm-pack --log-level warn build crate --profile "$profile" --no-opt --target web --no-pack \
    --out-dir "../$out" --out-name servodyn -- "$@"
  # --low-memory-unused: Rust's data starts above the stack, so addresses below 1 KiB are never
  # used; --zero-filled-memory: the module's own memory starts zeroed. Both let wasm-opt fold
  # constant addresses and drop zero data (≈ 1.5 kB gzip on the first module).
  # shellcheck disable=SC2086 # the level and its options: split on purpose
  wasm-opt $opt_args "${FEATURES[@]}" --low-memory-unused --zero-filled-memory \
    --strip-debug --strip-producers --strip-target-features \
    "$out/servodyn_bg.wasm" -o "$out/servodyn_bg.wasm"
}
# -ocimfs 40: a function is inlined into its only caller only when it is small (≤ 40 bytes).
# By default wasm-opt inlines any size, which folded the whole frame pipeline into one 83 kB
# function (the `frame` export's) that V8 compiles whole at the page's first call, on the main
# thread, branches the first frame never takes included; with a limit the first frame compiles
# only what it runs. 300 made the module 1.7 kB gzip smaller than no limit, 100 another 11 kB
# (227.4 → 216.3 kB); 40 another 5.5 kB (217.3 → 211.7 kB, session 9), its frames ≈ 5 % slower
# back to back (0.565 → 0.595 ms) and the page's first frame and figures no slower cold (their
# calls compile less): this module answers the frames only until the full one is on the page,
# the first seconds of a visit (the embedded panel keeps it; README, "Weight and load time").
build www/pkg web-small "-Oz -ocimfs 40" --no-default-features
build www/pkg-lab release -O3
# The first module has no `catalogue` export: the full one gives the pages its JSON.
node scripts/write-catalogue.mjs
