#!/usr/bin/env bash
# The test command of the README: set-up, then every test on the software adapter: the Rust
# tests (including the viewer under Xvfb, tests/viewer.rs), then the browser demo in headless
# Chromium (tests/browser/), which uses the native binary of the same release build.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sgltc-xdg}"
mkdir -p "$XDG_RUNTIME_DIR"
bash scripts/setup.sh
cargo test --release --workspace
bash scripts/build_web.sh
node --test tests/browser/
