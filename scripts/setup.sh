#!/usr/bin/env bash
# Installs what a job needs on a fresh Debian/Ubuntu machine; safe to run again.
#   bash scripts/setup.sh main   the main job (scripts/run.sh): lavapipe (software Vulkan) and
#                                EGL/GLES for llvmpipe, the adapter when there is no GPU; the
#                                viewer uses the display it is started on.
#   bash scripts/setup.sh test   the tests (scripts/test.sh): that, and Xvfb for the viewer test,
#                                rustfmt and clippy for the code checks, and for the browser demo
#                                Chromium (Debian's), Node with npm, the wasm32 target,
#                                wasm-bindgen-cli 0.2.130 (= the wasm-bindgen crate in
#                                Cargo.lock) and playwright-core.
set -euo pipefail
cd "$(dirname "$0")/.."
job="${1:-test}"

packages=(mesa-vulkan-drivers libvulkan1 libegl1 libgles2 libegl-mesa0)
if [ "$job" = test ]; then
  packages+=(xvfb xauth)
fi
need=()
for pkg in "${packages[@]}"; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need+=("$pkg")
done
if [ "$job" = test ]; then
  [ -x /usr/bin/chromium ] || need+=(chromium)
  command -v node >/dev/null || need+=(nodejs)
  command -v npm >/dev/null || need+=(npm)
fi
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing ${need[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

command -v cargo >/dev/null || { echo "setup: cargo not found; install Rust from https://rustup.rs" >&2; exit 1; }
[ "$job" = test ] || { echo "setup: done ($job)"; exit 0; }

if command -v rustup >/dev/null; then
  for c in rustfmt clippy; do
    rustup component list --installed | grep -q "^$c" || { echo "setup: adding the $c component"; rustup component add "$c"; }
  done
fi
if command -v rustup >/dev/null && ! rustup target list --installed | grep -q '^wasm32-unknown-unknown$'; then
  echo "setup: adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi
WASM_BINDGEN_VERSION=0.2.130
if ! wasm-bindgen --version 2>/dev/null | grep -q " $WASM_BINDGEN_VERSION"; then
  # Not --locked: a locked dependency version is missing from the registry (docs/toolchain.md).
  echo "setup: installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (about 3 min)"
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi
if [ ! -f node_modules/playwright-core/package.json ]; then
  echo "setup: npm ci (playwright-core; it drives /usr/bin/chromium and downloads no browser)"
  npm ci --no-audit --no-fund
fi
echo "setup: done ($job)"
