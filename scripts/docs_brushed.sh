#!/usr/bin/env bash
# The brushed-floor figures and numbers of README.md (*Anisotropic materials*): the default
# room and its brushed variant (assets/default_scene/brushed.json), full and indirect, `best`
# against the 4096-spp reference with the true anisotropic GGX, and the same comparison for
# the isotropic default scene. About 25 minutes on lavapipe, most of it the two references.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/sgltc-xdg}"
mkdir -p "$XDG_RUNTIME_DIR" docs/render
cargo build --release --quiet
sgltc=target/release/sgltc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for sc in brushed default; do
  s=assets/default_scene/$([ $sc = default ] && echo scene.json || echo brushed.json)
  $sgltc render --scene $s --size 320x240 --mode best --output full --out "$tmp/$sc-full.png"
  $sgltc render --scene $s --size 320x240 --mode best --output indirect --exposure 4 \
    --hdr "$tmp/$sc-best.pfm" --out "$tmp/$sc-best.png"
  $sgltc render --scene $s --size 320x240 --mode reference --spp 4096 --output indirect --exposure 4 \
    --hdr "$tmp/$sc-ref.pfm" --out "$tmp/$sc-ref.png"
  echo "$sc: best vs its reference"
  $sgltc compare "$tmp/$sc-best.pfm" "$tmp/$sc-ref.pfm" --out "$tmp/$sc-err.png" --scale 0.05
done
echo "brushed reference against the isotropic floor's best (the anisotropy ignored)"
$sgltc compare "$tmp/default-best.pfm" "$tmp/brushed-ref.pfm" --out "$tmp/ignored-err.png" --scale 0.05
$sgltc montage --out docs/render/brushed.png "$tmp/default-full.png=isotropic floor, full" \
  "$tmp/brushed-full.png=brushed floor, full" "$tmp/brushed-best.png=brushed, best, indirect x4" \
  "$tmp/brushed-ref.png=brushed, reference 4096 spp"
$sgltc montage --out docs/render/brushed_error.png "$tmp/brushed-err.png=brushed: best vs reference" \
  "$tmp/ignored-err.png=isotropic floor's best vs brushed reference"
