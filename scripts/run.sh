#!/usr/bin/env bash
# The main job of the README: set-up, then the accuracy benchmark of the integrators.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sgltc-xdg}"
mkdir -p "$XDG_RUNTIME_DIR"
bash scripts/setup.sh
cargo run --release -- bench-accuracy "$@"
