#!/usr/bin/env bash
# Stage: the native Rust tests (unit, integration against tests/fixtures, doc tests).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
cargo test
