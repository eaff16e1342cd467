#!/usr/bin/env bash
# Stage: strict TypeScript type-check of www/src against the generated .d.ts of the core.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
bash scripts/build-wasm.sh   # www/pkg/servodyn.d.ts is generated
tsc --noEmit -p tsconfig.json
echo "tsc: no type errors"
