#!/usr/bin/env bash
# The test command of the README: set-up, then the code checks (format, lints, docs, the
# math building alone), then every test on the software adapter: the Rust tests (including
# the viewer under Xvfb, tests/viewer.rs), then the browser demo in headless Chromium
# (tests/browser/), which uses the native binary of the same release build.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sgltc-xdg}"
mkdir -p "$XDG_RUNTIME_DIR"
bash scripts/setup.sh test
echo "test: cargo fmt --check"
cargo fmt --all -- --check
echo "test: clippy (warnings are errors)"
cargo clippy --workspace --all-targets -- -D warnings
echo "test: rustdoc (warnings are errors, doc tests run below)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps
echo "test: the mathematics builds without the GPU stack"
cargo build -p sgltc --no-default-features
if cargo tree -p sgltc-fit -e normal | grep -E '^.*(wgpu|winit|egui|eframe) v' >/dev/null; then
  echo "test: sgltc-fit depends on the GPU or GUI stack:" >&2
  cargo tree -p sgltc-fit -e normal | grep -E '(wgpu|winit|egui|eframe) v' >&2
  exit 1
fi
echo "test: cargo test --release"
cargo test --release --workspace
bash scripts/build_web.sh
node --test tests/browser/
