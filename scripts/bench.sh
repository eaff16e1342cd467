#!/usr/bin/env bash
# `npm run bench`: the criterion benchmarks (native) and the same work timed in the browser's
# WebAssembly (www/bench.html in headless Chromium), printed as JSON.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
bash scripts/setup.sh --with-browser
if compgen -G "crate/benches/*.rs" >/dev/null; then
  say "criterion benchmarks (native)"
  cargo bench -p servodyn
else
  say "no criterion benchmarks under crate/benches/ yet"
fi
bash scripts/build.sh
say "browser benchmark (WebAssembly in headless Chromium)"
node scripts/bench-browser.mjs "${BENCH_BATCHES:-31}"
