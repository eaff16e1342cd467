#!/usr/bin/env bash
# Build the two WebAssembly modules with their JS glue and .d.ts (README, "Weight and load time"):
# - www/pkg/: the first screen's module, without the `lab` feature (no CSV import, fit or
#   optimiser, measured data), Cargo profile `web-small` (opt-level "z"), then wasm-opt -Oz;
# - www/pkg-lab/: the full module, fetched on first use (the optimiser's worker) or once the
#   first figures are on screen and the page is idle (the measured-data view and its worker),
#   profile `release` (opt-level 3), then wasm-opt -O3.
# Both without names, producers or feature sections (what a browser never reads).
# wasm-opt comes from the npm package binaryen.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
command -v wasm-opt >/dev/null || die "wasm-opt is missing: run scripts/setup.sh (npm package binaryen)"
# What rustc's wasm32 target emits (wasm-bindgen drops the section that would let wasm-opt detect it).
FEATURES=(--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals
  --enable-reference-types --enable-multivalue)

# build OUT_DIR PROFILE WASM_OPT_LEVEL [CARGO_ARGS...]
build() {
  local out="$1" profile="$2" level="$3"
  shift 3
  wasm-pack --log-level warn build crate --profile "$profile" --no-opt --target web --no-pack \
    --out-dir "../$out" --out-name servodyn -- "$@"
  # --low-memory-unused: Rust's data starts above the stack, so addresses below 1 KiB are never
  # used; --zero-filled-memory: the module's own memory starts zeroed. Both let wasm-opt fold
  # constant addresses and drop zero data (≈ 1.5 kB gzip on the first module).
  wasm-opt "$level" "${FEATURES[@]}" --low-memory-unused --zero-filled-memory \
    --strip-debug --strip-producers --strip-target-features \
    "$out/servodyn_bg.wasm" -o "$out/servodyn_bg.wasm"
}
build www/pkg web-small -Oz --no-default-features
build www/pkg-lab release -O3
