#!/usr/bin/env bash
# `npm run bench`: the criterion benchmarks (native) and the same work timed in the browser's
# WebAssembly (www/bench.html in headless Chromium), then the site's weight and speed: bytes of
# the first screen (gzip), load time to the first figures (cold and warm, median of 10 loads,
# bytes transferred on a first visit) beside this machine's floor for it, and memory after heavy
# use, all printed as JSON.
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
say "sizes: first screen, modules, standalone file (gzip level 6, as a static host serves them)"
node scripts/size-check.mjs --json
say "load: navigation → first figures in headless Chromium, cold and warm"
node scripts/bench-load.mjs "${LOAD_RUNS:-10}"
say "load floor: pages that do a part of the first screen's work and nothing else, timed the same way"
node scripts/load-floor.mjs "${LOAD_RUNS:-10}"
say "memory: every view open, after an optimisation and a 1e6-row import"
node scripts/bench-memory.mjs
