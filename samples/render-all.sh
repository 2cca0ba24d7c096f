#!/usr/bin/env bash
# Renders every sample into docs/ (PNG), each with the light it is designed for (stored in
# its scene.svg's metadata: `dlls-demo store scene.svg --print` shows it).
# Usage: samples/render-all.sh [BUILD_DIR] [QUALITY]
#   still-life     window blinds across a still life, slightly soft (the flagship)
#   poster         stained glass on a poster with floating cards; a lamp at finite distance
#   low-sun        a low sun: long, warm shadows
#   overhead-spot  a soft overhead spot: a large anisotropic emitter close behind the gel
#   business-card  a document in millimetres (Inkscape's form), rendered at 150 dpi
#   two-lights     a warm key and a cool fill: two lights of different colours, two shadows each
#   city-map       a city map with hundreds of raised buildings (samples/city-map/generate.py)
#   embossed-badge shaped tops (data-profile): a bevelled badge, embossed lettering, a dome,
#                  a bevelled star, a tilted tag, with the art lit at its tops
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../build}" && pwd)"
quality="${2:-final}"
docs="$here/../docs"
mkdir -p "$docs"
docs="$(cd "$docs" && pwd)"
for name in still-life poster low-sun overhead-spot two-lights; do
    "$build/bin/dlls-demo" render "$here/$name/scene.svg" -o "$docs/$name.png" --quality "$quality"
done
# (At half its size: a 1600 x 1000 map, pictured small.)
"$build/bin/dlls-demo" render "$here/city-map/scene.svg" -o "$docs/city-map.png" \
    --quality "$quality" --scale 0.5
"$build/bin/dlls-demo" render "$here/business-card/scene.svg" -o "$docs/business-card.png" \
    --quality "$quality" --dpi 150
"$build/bin/dlls-demo" render "$here/embossed-badge/scene.svg" -o "$docs/embossed-badge.png" \
    --quality "$quality" --light-art
echo "wrote $docs/{still-life,poster,low-sun,overhead-spot,two-lights,city-map,business-card,embossed-badge}.png"
