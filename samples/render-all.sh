#!/usr/bin/env bash
# Renders every sample into docs/ (PNG), with the light each sample is designed for.
# Usage: samples/render-all.sh [BUILD_DIR] [QUALITY]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
quality="${2:-final}"
demo="$build/bin/dlls-demo"
docs="$here/../docs"
mkdir -p "$docs"

# Flagship: window blinds across a still life, slightly soft.
"$demo" render "$here/still-life/scene.svg" -o "$docs/still-life.png" --quality "$quality" \
    --gel "$here/still-life/blinds.svg" --rect 60,20,680,460 --shadow-dir 1,0.35 --alpha-s 0.75 \
    --blur 3,1.5,20 --ambient 0.25
# Stained glass on a poster with floating cards; a lamp at finite distance (alpha_e > 0).
"$demo" render "$here/poster/scene.svg" -o "$docs/poster.png" --quality "$quality" \
    --gel "$here/poster/stained-glass.svg" --rect 30,40,540,720 --shadow-dir 0.6,1 --alpha-s 0.85 \
    --blur 4,4 --alpha-e 0.15 --gel-height 200 --ambient 0.35
# A low sun: long, warm shadows.
"$demo" render "$here/low-sun/scene.svg" -o "$docs/low-sun.png" --quality "$quality" \
    --gel "$here/low-sun/sunset.svg" --shadow-dir 1,0.15 --alpha-s 0.3 --blur 2,1 --ambient 0.3
# A soft overhead spot: a large anisotropic emitter close behind the gel.
"$demo" render "$here/overhead-spot/scene.svg" -o "$docs/overhead-spot.png" --quality "$quality" \
    --gel "$here/overhead-spot/spot.svg" --rect 60,0,480,400 --shadow-dir 0.2,1 --alpha-s 0.97 \
    --blur 22,14,0 --alpha-e 0.4 --ambient 0.15
echo "wrote $docs/{still-life,poster,low-sun,overhead-spot}.png"
