#!/usr/bin/env bash
# Stage: Rust formatting.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
cargo fmt --all -- --check
