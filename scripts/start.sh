#!/usr/bin/env bash
# `npm start`: set up what is missing, build the release site, serve it on localhost.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
bash scripts/setup.sh
bash scripts/build.sh
exec node scripts/serve.mjs www/dist "${PORT:-8080}"
