# Shared by every script under scripts/: repository root, PATH and small helpers.
# Sourced, not executed. Needs nothing from node_modules.

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ROOT
# cargo-installed tools (wasm-pack, wasm-bindgen) and the npm tools (tsc, vite, and binaryen's
# wasm-opt, which wasm-pack picks up from PATH) are found the same way from a shell or from npm.
export PATH="$HOME/.cargo/bin:$ROOT/node_modules/.bin:$PATH"

say() { printf '\033[1m[servodyn]\033[0m %s\n' "$*"; }
die() { printf '\033[1;31m[servodyn] error:\033[0m %s\n' "$*" >&2; exit 1; }

# The wasm-bindgen version that Cargo.lock resolved; wasm-bindgen-cli must match it exactly.
wasm_bindgen_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' "$ROOT/Cargo.lock"
}
