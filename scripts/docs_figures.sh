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
$sgltc compare "$tmp/exact.pfm" "$tmp/reference.pfm" --out "$tmp/exact_vs_reference.png"
$sgltc montage --out docs/render/error_vs_exact.png "$tmp/ltc_vs_exact.png=ltc (paper) vs exact" \
  "$tmp/taylor_vs_exact.png=taylor (best) vs exact"
$sgltc montage --out docs/render/error_vs_reference.png "$tmp/ltc_vs_reference.png=ltc (paper) vs reference" \
  "$tmp/taylor_vs_reference.png=taylor (best) vs reference"
$sgltc render --size 320x240 --out docs/render/full_taylor.png

echo "== synthetic panel field, 4096 reflector triangles, 256x256: per-tile culling"
$sgltc render --scene synthetic:4096 --size 256x256 --mode taylor --output indirect --exposure 4 --cull off \
  --hdr "$tmp/all.pfm" --out "$tmp/all.png"
$sgltc render --scene synthetic:4096 --size 256x256 --mode taylor --output indirect --exposure 4 --cull 1e-4 \
  --hdr "$tmp/culled.pfm" --out "$tmp/culled.png"
$sgltc compare "$tmp/culled.pfm" "$tmp/all.pfm" --out "$tmp/culled_err.png"
$sgltc montage --out docs/perf/culling_synthetic_4096.png "$tmp/all.png=all triangles" \
  "$tmp/culled.png=culled, eps 1e-4" "$tmp/culled_err.png=|culled - all|"
echo "== scenes: the McGuire Cornell boxes and a glTF room, 256x256, full and indirect"
mkdir -p docs/scenes
for b in original glossy sphere mirror; do
  $sgltc render --scene assets/cornell/$b.json --size 256x256 --out "$tmp/$b.png"
  $sgltc render --scene assets/cornell/$b.json --size 256x256 --output indirect --exposure 4 \
    --out "$tmp/${b}_indirect.png"
done
$sgltc montage --out docs/scenes/cornell_boxes.png "$tmp/original.png=Original" "$tmp/glossy.png=Glossy" \
  "$tmp/sphere.png=Sphere" "$tmp/mirror.png=Mirror"
$sgltc montage --out docs/scenes/cornell_boxes_indirect.png "$tmp/original_indirect.png=Original, indirect x4" \
  "$tmp/glossy_indirect.png=Glossy, indirect x4" "$tmp/sphere_indirect.png=Sphere, indirect x4" \
  "$tmp/mirror_indirect.png=Mirror, indirect x4"
$sgltc montage --out docs/scenes/cornell_glossy.png "$tmp/glossy.png=Glossy box, full" \
  "$tmp/glossy_indirect.png=Glossy box, indirect x4"
cargo run --release --quiet --example gltf_room -- "$tmp/room.glb"
$sgltc render --scene "$tmp/room.glb" --size 256x256 --out "$tmp/room.png"
$sgltc render --scene "$tmp/room.glb" --size 256x256 --output indirect --exposure 4 --out "$tmp/room_indirect.png"
$sgltc montage --out docs/scenes/gltf_room.png "$tmp/room.png=glTF test room, full" \
  "$tmp/room_indirect.png=glTF test room, indirect x4"
# Khronos' BoxTextured sample (CC BY 4.0, Cesium), not vendored: pass its .gltf to draw it.
if [ -n "${SGLTC_BOX_TEXTURED:-}" ]; then
  printf '{"model": "%s", "reflectors": ["Mesh"]}\n' "$(realpath "$SGLTC_BOX_TEXTURED")" > "$tmp/box.json"
  $sgltc render --scene "$tmp/box.json" --size 256x256 --out "$tmp/box.png"
  $sgltc montage --out docs/scenes/box_textured.png "$tmp/box.png=Khronos BoxTextured (CC BY 4.0, Cesium)"
fi
echo "wrote docs/render/*.png, docs/perf/culling_synthetic_4096.png and docs/scenes/*.png"
