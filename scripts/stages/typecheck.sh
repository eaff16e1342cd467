#!/usr/bin/env bash
# Stage: strict TypeScript type-check of www/src against the generated .d.ts of the core.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
bash scripts/build-wasm.sh   # www/pkg/servodyn.d.ts is generated
tsc --noEmit -p tsconfig.json
# The generated declarations themselves (the project skips library checks): a Rust type whose
# TypeScript does not compile fails here.
tsc --noEmit --strict --exactOptionalPropertyTypes --skipLibCheck false --lib esnext,dom www/pkg/servodyn.d.ts
echo "tsc: no type errors"
