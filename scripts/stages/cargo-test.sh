#!/usr/bin/env bash
# Stage: the native Rust tests (unit, integration against tests/fixtures, doc tests), built with
# the `ci-test` profile (Cargo.toml: optimised, debug assertions and overflow checks on), which
# runs the numeric suites many times faster than a debug build. `cargo test` works the same, slower.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
cargo test --profile ci-test --no-fail-fast
