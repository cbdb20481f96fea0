#!/usr/bin/env bash
# Builds the browser demo and serves it on http://127.0.0.1:${PORT:-8080}/ (WebGPU needs a
# secure context; 127.0.0.1 is one). Open it in a browser with WebGPU.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build_web.sh
exec node tests/browser/serve.mjs --port "${PORT:-8080}"
