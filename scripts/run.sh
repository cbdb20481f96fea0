#!/usr/bin/env bash
# The main job of the README: set-up, then the default scene rendered headless to out.png
# (extra arguments go to `sgltc render`, e.g. --mode exact --size 640x480).
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sgltc-xdg}"
mkdir -p "$XDG_RUNTIME_DIR"
bash scripts/setup.sh
cargo run --release -- render --out out.png "$@"
