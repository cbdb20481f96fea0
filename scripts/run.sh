#!/usr/bin/env bash
# The main job of the README: set-up, then, on a machine with a display, the interactive
# viewer (`sgltc view`); headless, the default scene rendered to out.png. Extra arguments go
# to `sgltc view` or `sgltc render`, e.g. --mode exact --size 640x480.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sgltc-xdg}"
mkdir -p "$XDG_RUNTIME_DIR"
bash scripts/setup.sh main
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${SGLTC_HEADLESS:-}" ]; then
  cargo run --release -- view "$@"
else
  cargo run --release -- render --out out.png "$@"
fi
