#!/usr/bin/env bash
# `npm run dev`: Vite's dev server with hot reload of the TypeScript; re-run scripts/build-wasm.sh
# after changing Rust.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
bash scripts/setup.sh
bash scripts/build-wasm.sh
exec vite --config www/vite.config.ts
