#!/usr/bin/env bash
# images/gallery.sh: the pictures of README.md's "What it draws", one per display feature, made
# with the built `facet` (default build/frontends/facet; set FACET to use another) from the
# bundled sample part and the project's own test files. Writes images/gallery/*.png and one GIF.
#
#   bash scripts/demo.sh >/dev/null && bash images/gallery.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
facet=${FACET:-build/frontends/facet}
[[ -x $facet ]] || { echo "gallery: no $facet (build it first: bash scripts/demo.sh)" >&2; exit 1; }
out=images/gallery
mkdir -p "$out"
part=samples/bracket.stl
iso=(--up +Z --view iso --resolution 480,300)

shot() { # NAME MODEL... -- OPTIONS...
    local name=$1; shift
    echo "gallery: $name"
    "$facet" render "$@" -o "$out/$name.png" >/dev/null
}

shot solid "$part" "${iso[@]}"
prims=tests/data/vrml/primitives_v2.wrl
shot wireframe "$prims" --view iso --resolution 480,300 --mode wireframe
shot points "$prims" --view iso --resolution 480,300 --mode points --point-size 2
shot solid_edges "$part" "${iso[@]}" -e --material silver
shot solid_wireframe "$prims" --view iso --resolution 480,300 --mode solid+wireframe \
    --edge-color 0.1,0.2,0.6
shot texture_wood "$part" "${iso[@]}" --texture tests/data/images/wood.png
shot texture_marble_box "$part" "${iso[@]}" --texture tests/data/images/marble.png \
    --texture-mapping box
shot cut_cap "$part" "${iso[@]}" --cut=-xz --cut-cap --material gold
shot cut_hatch_two_planes "$part" "${iso[@]}" --cut=-xz --cut yz --cut-offset 5 --cut-cap \
    --cut-hatch
shot fog_linear "$part" "${iso[@]}" --fog linear --grid
shot grid "$part" "${iso[@]}" --grid --material chrome
shot walk "$part" --up +Z --resolution 480,300 --grid --walk --fog exp2
shot orthographic_top "$part" --up +Z --view top --resolution 480,300 --camera-orthographic
shot azimuth_elevation "$part" "${iso[@]}" --camera-azimuth-angle 40 --camera-elevation-angle 15
shot anaglyph_red_blue "$part" "${iso[@]}"  --stereo anaglyph
shot anaglyph_red_cyan_colors "$part" "${iso[@]}" --stereo anaglyph --anaglyph red-cyan \
    --anaglyph-colors --material gold
shot side_by_side "$part" --up +Z --view iso --resolution 320,300 --stereo side-by-side
shot anti_aliasing_8 "$part" "${iso[@]}" --anti-aliasing 8 -e
shot transparency tests/data/vrml/transparency_v2.wrl --resolution 480,300
shot sheet "$part" tests/data/stl/cube_viscam_binary.stl tests/data/vrml/primitives_v2.wrl \
    tests/data/vrml/transparency_v2.wrl --resolution 640,400 --view iso
echo "gallery: turntable"
"$facet" render "$part" --up +Z --view iso --resolution 240,150 --turntable 12 \
    -o "$out/turntable.gif" >/dev/null
echo "gallery: wrote $out"
