#!/usr/bin/env bash
# Stage: the exported WebAssembly API, tested in headless Chromium (wasm-bindgen-test, driven by
# chromedriver). Only the browser test files: crate/tests/web*.rs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
tests=()
for file in crate/tests/web*.rs; do tests+=(--test "$(basename "$file" .rs)"); done
CHROMEDRIVER="${CHROMEDRIVER:-$(command -v chromedriver)}" \
  wasm-pack test --headless --chrome crate "${tests[@]}"
