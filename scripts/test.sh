#!/usr/bin/env bash
# The test command of the README: set-up, then every test on the software adapter.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sgltc-xdg}"
mkdir -p "$XDG_RUNTIME_DIR"
bash scripts/setup.sh
cargo test --release --workspace
