#!/usr/bin/env bash
# Stage: clippy with warnings as errors, natively (lib, CLI, tests, benches) and for wasm32 (so
# the bindings and the browser tests, compiled only there, are linted too), with and without the
# `lab` feature (the web page's two modules, scripts/build-wasm.sh).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
cargo clippy --all-targets -- -D warnings
cargo clippy --target wasm32-unknown-unknown --lib -- -D warnings
# The browser tests (crate/tests/web*.rs) compile for wasm32 only: lint them there too.
cargo clippy --target wasm32-unknown-unknown --tests -- -D warnings
cargo clippy --target wasm32-unknown-unknown --lib --no-default-features -- -D warnings
