#include "bench_scene.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace bench {
namespace {

std::vector<char> readFile(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

BenchScene loadBenchScene(const std::string &samplesDir, const std::string &name,
                          const dlls::Instance &instance, const dlls::RenderApi &api) {
    BenchScene s;
    s.name = name;
    s.dir = samplesDir + "/" + name;
    s.svg = readFile(s.dir + "/scene.svg");
    const dlls::Scene scene = api.loadScene(s.svg.data(), s.svg.size(), s.dir.c_str());
    const dlls_scene_info info = api.info(scene);
    s.canvasX = info.canvas.x;
    s.canvasY = info.canvas.y;
    s.canvasWidth = info.canvas.width;
    s.canvasHeight = info.canvas.height;

    // Each sample stores the light it is designed for in its own metadata.
    const dlls::DocumentApi documents(instance);
    const auto stored = documents.readSvg(s.svg);
    if (!stored) throw std::runtime_error(s.dir + "/scene.svg stores no light");
    s.light = stored->params;
    if (stored->gel[0]) s.gelPath = s.dir + "/" + stored->gel;
    return s;
}

View fillView(const BenchScene &scene, int width, int height) {
    View v;
    v.scale = std::max(width / scene.canvasWidth, height / scene.canvasHeight);
    v.width = width;
    v.height = height;
    v.origin[0] = scene.canvasX + 0.5 * (scene.canvasWidth - width / v.scale);
    v.origin[1] = scene.canvasY + 0.5 * (scene.canvasHeight - height / v.scale);
    return v;
}

dlls_render_request viewRequest(const View &view, uint32_t quality, dlls_rect_i window,
                                uint32_t threads) {
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.quality = quality;
    r.origin[0] = view.origin[0];
    r.origin[1] = view.origin[1];
    r.scale = view.scale;
    r.window = window;
    r.threads = threads;
    return r;
}

}  // namespace bench
