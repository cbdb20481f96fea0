#!/usr/bin/env bash
# Regenerates the renderer and culling figures in docs/ from the sgltc CLI (the fit's figures
# come from `sgltc-fit report --plots docs/fit`, the browser's from SGLTC_UPDATE_DOCS=1 in
# tests/browser, the benchmark plot from `sgltc bench`). About 15 minutes on lavapipe, most
# of it the 16384-spp reference.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sgltc-xdg}"
mkdir -p "$XDG_RUNTIME_DIR" docs/render docs/perf
cargo build --release --quiet
sgltc=target/release/sgltc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "== default scene, 320x240, indirect light per mode"
for m in ltc taylor exact; do
  $sgltc render --size 320x240 --mode $m --output indirect --exposure 4 --hdr "$tmp/$m.pfm" --out "$tmp/$m.png"
done
$sgltc render --size 320x240 --mode reference --spp 16384 --output indirect --exposure 4 \
  --hdr "$tmp/reference.pfm" --out "$tmp/reference.png"
$sgltc montage --out docs/render/indirect_modes.png "$tmp/ltc.png=ltc (paper), indirect" \
  "$tmp/taylor.png=taylor (best), indirect" "$tmp/exact.png=exact, indirect" \
  "$tmp/reference.png=reference (MC 16384 spp)"
for m in ltc taylor; do
  $sgltc compare "$tmp/$m.pfm" "$tmp/exact.pfm" --out "$tmp/${m}_vs_exact.png" --scale 0.01
  $sgltc compare "$tmp/$m.pfm" "$tmp/reference.pfm" --out "$tmp/${m}_vs_reference.png" --scale 0.05
done
$sgltc montage --out docs/render/error_vs_exact.png "$tmp/ltc_vs_exact.png=ltc (paper) vs exact" \
  "$tmp/taylor_vs_exact.png=taylor (best) vs exact"
$sgltc montage --out docs/render/error_vs_reference.png "$tmp/ltc_vs_reference.png=ltc (paper) vs reference" \
  "$tmp/taylor_vs_reference.png=taylor (best) vs reference"
$sgltc render --size 320x240 --out docs/render/full_taylor.png

echo "== synthetic panel field, 4096 reflector triangles, 256x256: per-tile culling"
$sgltc render --scene synthetic:4096 --size 256x256 --mode taylor --output indirect --exposure 4 \
  --hdr "$tmp/all.pfm" --out "$tmp/all.png"
$sgltc render --scene synthetic:4096 --size 256x256 --mode taylor --output indirect --exposure 4 --cull 1e-4 \
  --hdr "$tmp/culled.pfm" --out "$tmp/culled.png"
$sgltc compare "$tmp/culled.pfm" "$tmp/all.pfm" --out "$tmp/culled_err.png"
$sgltc montage --out docs/perf/culling_synthetic_4096.png "$tmp/all.png=all triangles" \
  "$tmp/culled.png=culled, eps 1e-4" "$tmp/culled_err.png=|culled - all|"
echo "wrote docs/render/*.png and docs/perf/culling_synthetic_4096.png"
