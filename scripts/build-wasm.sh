#!/usr/bin/env bash
# Build the WebAssembly module (release) into www/pkg/ with its JS glue and .d.ts.
# wasm-opt -O3 (crate/Cargo.toml's wasm-pack metadata) comes from the npm package binaryen.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
command -v wasm-opt >/dev/null || die "wasm-opt is missing: run scripts/setup.sh (npm package binaryen)"
wasm-pack --log-level warn build crate --release --target web --no-pack \
  --out-dir ../www/pkg --out-name servodyn
