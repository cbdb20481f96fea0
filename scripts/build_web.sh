#!/usr/bin/env bash
# Builds the browser demo into web/pkg/: the library for wasm32 (cargo, honouring
# CARGO_TARGET_DIR) and wasm-bindgen's JS glue. No trunk or wasm-pack. SGLTC_WASM_OPT=1 also
# shrinks it with npm's binaryen (npm install binaryen; Debian's wasm-opt breaks the module).
set -euo pipefail
cd "$(dirname "$0")/.."
WASM_BINDGEN_VERSION=0.2.130 # = the wasm-bindgen crate pinned in Cargo.toml
target_dir="${CARGO_TARGET_DIR:-target}"

if ! command -v wasm-bindgen >/dev/null; then
  echo "build_web: wasm-bindgen not found; cargo install wasm-bindgen-cli --version $WASM_BINDGEN_VERSION (or bash scripts/setup.sh test)" >&2
  exit 1
fi
if ! wasm-bindgen --version | grep -q " $WASM_BINDGEN_VERSION"; then
  echo "build_web: $(wasm-bindgen --version) found, need $WASM_BINDGEN_VERSION: cargo install wasm-bindgen-cli --version $WASM_BINDGEN_VERSION --force" >&2
  exit 1
fi
if command -v rustup >/dev/null && ! rustup target list --installed | grep -q wasm32-unknown-unknown; then
  echo "build_web: rustup target add wasm32-unknown-unknown (or bash scripts/setup.sh test)" >&2
  exit 1
fi

cargo build --release --lib --target wasm32-unknown-unknown --no-default-features --features app
rm -rf web/pkg
wasm-bindgen --target web --no-typescript --out-dir web/pkg "$target_dir/wasm32-unknown-unknown/release/sgltc.wasm"
if [ "${SGLTC_WASM_OPT:-0}" = 1 ]; then
  if [ -x node_modules/.bin/wasm-opt ]; then
    node_modules/.bin/wasm-opt -Oz --enable-bulk-memory --enable-nontrapping-float-to-int \
      web/pkg/sgltc_bg.wasm -o web/pkg/sgltc_bg.wasm
  else
    echo "build_web: SGLTC_WASM_OPT=1 needs npm's binaryen: npm install binaryen" >&2
    exit 1
  fi
fi
echo "build_web: web/pkg/ ($(du -h web/pkg/sgltc_bg.wasm | cut -f1) of wasm)"
