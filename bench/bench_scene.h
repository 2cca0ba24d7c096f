// bench_scene.h: a sample scene as the benchmark renders it (SVG, gel, light, view).
#pragma once

#include <dlls/cpp/edit.hpp>

#include <string>
#include <vector>

namespace bench {

struct BenchScene {
    std::string name, dir;
    std::vector<char> svg;
    std::string gelPath;  // empty: white
    dlls_light_params light{};
    double canvasX = 0, canvasY = 0, canvasWidth = 0, canvasHeight = 0;
};

// Loads samples/<name>/scene.svg and the light it stores (dlls.document/1). Throws
// std::runtime_error.
BenchScene loadBenchScene(const std::string &samplesDir, const std::string &name,
                          const dlls::Instance &instance, const dlls::RenderApi &api);

// A width x height view that covers the canvas (scale to fill, centred crop).
struct View {
    double origin[2] = {0, 0};
    double scale = 1;
    int width = 0, height = 0;
};
View fillView(const BenchScene &scene, int width, int height);

// A request for `window` of the view's pixel grid at `quality` (no buffers attached).
dlls_render_request viewRequest(const View &view, uint32_t quality, dlls_rect_i window,
                                uint32_t threads);

}  // namespace bench
