#!/usr/bin/env bash
# Idempotent set-up, called by `npm start` and `npm test` (and safe to run by hand).
# Installs, only where absent: the wasm32 Rust target, wasm-pack, the wasm-bindgen CLI that
# matches Cargo.lock exactly, the npm dependencies, and with --with-browser Debian's Chromium and
# ChromeDriver. A second run checks versions only and takes a few seconds.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

WASM_PACK_VERSION="0.15.1"
NODE_MIN="20.19.0"
with_browser=0
for arg in "$@"; do
  case "$arg" in
    --with-browser) with_browser=1 ;;
    *) die "unknown option $arg (known: --with-browser)" ;;
  esac
done

# --- toolchains that must already be there ---------------------------------------------------
command -v cargo >/dev/null && command -v rustup >/dev/null ||
  die "Rust is missing: install rustup (https://rustup.rs), then run this again."
command -v node >/dev/null && command -v npm >/dev/null ||
  die "Node.js >= $NODE_MIN with npm is missing: install it (e.g. Debian's nodejs + npm, or nvm)."
node -e "
  const [a, b, c] = process.versions.node.split('.').map(Number);
  const [x, y, z] = '$NODE_MIN'.split('.').map(Number);
  process.exit(a > x || (a === x && (b > y || (b === y && c >= z))) ? 0 : 1);
" || die "Node.js $(node --version) is too old: Vite 8 needs >= $NODE_MIN."

# --- Rust side ---------------------------------------------------------------------------------
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the Rust target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi

if [[ "$(wasm-pack --version 2>/dev/null || true)" != "wasm-pack $WASM_PACK_VERSION" ]]; then
  say "installing wasm-pack $WASM_PACK_VERSION (cargo install, a few minutes)"
  cargo install wasm-pack --version "$WASM_PACK_VERSION" --locked
fi

wb_version="$(wasm_bindgen_version)"
[[ -n "$wb_version" ]] || die "could not read the wasm-bindgen version from Cargo.lock"
if [[ "$(wasm-bindgen --version 2>/dev/null || true)" != "wasm-bindgen $wb_version" ]]; then
  # Without --locked on purpose: the CLI's own lock file pins crates that no longer build with
  # the current toolchain; the version itself is pinned exactly.
  say "installing wasm-bindgen-cli $wb_version (matches Cargo.lock; cargo install, ~10 minutes)"
  cargo install wasm-bindgen-cli --version "$wb_version"
fi

# --- npm side ----------------------------------------------------------------------------------
# npm writes node_modules/.package-lock.json on every install: older than package-lock.json means
# the dependencies changed since the last install.
marker="$ROOT/node_modules/.package-lock.json"
if [[ ! -f "$marker" || "$ROOT/package-lock.json" -nt "$marker" ]]; then
  say "installing npm dependencies (npm ci)"
  (cd "$ROOT" && npm ci --no-audit --no-fund)
fi

# --- browser for the tests ---------------------------------------------------------------------
if (( with_browser )); then
  if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
    packages="chromium chromium-driver"
    if [[ "$(id -u)" == 0 ]]; then
      sudo=()
    elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
      sudo=(sudo)
    else
      die "the browser tests need Chromium and ChromeDriver at /usr/bin/chromium and
       /usr/bin/chromedriver. Install them as root, then run this again:
         apt-get update && apt-get install -y $packages"
    fi
    say "installing $packages (apt-get)"
    "${sudo[@]}" apt-get update -q
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q $packages
  fi
fi

say "set-up complete"
