#!/usr/bin/env bash
# `npm run bench:peer`: the peer benchmark (python-control / scipy, tests/fixtures/peer/) and
# servodyn's W1–W8, natively and as WebAssembly in headless Chromium, back to back on this
# machine; prints the medians, the ratios t_peer/t_servodyn and the load during each run.
#   PEER_PYTHON=/path/to/python   an interpreter that already has numpy, scipy and control
#                                 (default: a venv under target/peer-bench/, made from PyPI
#                                 with the versions pinned in tests/reference/requirements.txt)
#   PEER_QUICK=1                  a smoke run with few repeats (not for reporting)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
bash scripts/setup.sh --with-browser
OUT="${CARGO_TARGET_DIR:-$ROOT/target}/peer-bench"
mkdir -p "$OUT"

PY="${PEER_PYTHON:-}"
if [[ -z "$PY" ]]; then
  PY="$OUT/venv/bin/python"
  if [[ ! -x "$PY" ]]; then
    say "creating the peer's virtual environment ($OUT/venv) from PyPI"
    python3 -m venv "$OUT/venv" || die "python3 -m venv failed (Debian: apt-get install python3-venv)"
    grep -E '^(numpy|scipy|control)==' tests/reference/requirements.txt >"$OUT/requirements.txt"
    "$PY" -m pip install --quiet --disable-pip-version-check -r "$OUT/requirements.txt"
  fi
fi
"$PY" -c 'import numpy, scipy, control' || die "$PY lacks numpy, scipy or control"

say "building servodyn: the native benchmark and the site"
cargo bench --no-run -q -p servodyn --bench peer
bash scripts/build.sh
node scripts/peer-bench.mjs "$PY" "$OUT"
