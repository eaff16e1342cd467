#!/usr/bin/env bash
# Stage: the exported WebAssembly API, tested in headless Chromium (wasm-bindgen-test, driven by
# chromedriver). Only the browser test files: crate/tests/web*.rs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
tests=()
for file in crate/tests/web*.rs; do tests+=(--test "$(basename "$file" .rs)"); done
# The runner gives each test file 20 s in all by default; web_robust.rs runs its 15 s seeded
# fuzz of every export after its other tests, in a debug build on a loaded machine.
CHROMEDRIVER="${CHROMEDRIVER:-$(command -v chromedriver)}" \
  WASM_BINDGEN_TEST_TIMEOUT="${WASM_BINDGEN_TEST_TIMEOUT:-90}" \
  wasm-pack test --headless --chrome crate "${tests[@]}"
