// peers.h: what the SVG ecosystem renders at the same canvas size, timed the same way.
//   art      librsvg rendering the scene's art alone (no light)
//   spot     librsvg rendering the art under an SVG feDiffuseLighting + feSpotLight filter,
//            SVG's own lighting primitive (local Lambert shading of a bump map; no shadows)
#pragma once

#include <string>
#include <vector>

#include "bench_scene.h"

namespace bench {

// Median milliseconds of `runs` renders of the art into a view-sized Cairo surface.
double timeLibrsvgArt(const BenchScene &scene, const View &view, int runs);
double timeLibrsvgSpotLight(const BenchScene &scene, const View &view, int runs);

// The filter document timeLibrsvgSpotLight renders (the scene nested under the filter).
std::string spotLightDocument(const BenchScene &scene);

}  // namespace bench
