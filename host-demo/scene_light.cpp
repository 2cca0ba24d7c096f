#include "scene_light.h"

#include <filesystem>
#include <stdexcept>

namespace demo {

namespace fs = std::filesystem;

std::string gelPathForDocument(const std::string &gel, const std::string &svgDir) {
    if (gel.empty()) return gel;
    const fs::path absolute = fs::absolute(gel).lexically_normal();
    const fs::path relative = absolute.lexically_relative(fs::absolute(svgDir).lexically_normal());
    if (!relative.empty() && *relative.begin() != "..") return relative.generic_string();
    throw std::runtime_error(
        "the gel " + gel + " is outside " + svgDir +
        ": a document names gels inside its own folder (move or copy it there)");
}

dlls::Gel loadSceneGel(const dlls::RenderApi &api, const SceneLight &light,
                       const std::string &svgDir, const std::vector<std::string> &allowedDirs) {
    if (light.fromDocument)
        return light.storedGel.empty() ? dlls::Gel()
                                       : api.loadStoredGel(svgDir, light.storedGel, allowedDirs);
    return light.gelPath.empty() ? dlls::Gel() : api.loadGel(light.gelPath);
}

SceneLight resolveSceneLight(const dlls::Instance &instance, const std::vector<char> &svg,
                             const std::string &svgDir, const dlls_rect_d &canvas,
                             const LightOptions &options, bool optionsGiven) {
    const dlls::LightApi lightApi(instance);
    SceneLight out;
    out.params = lightApi.defaults();
    out.params.texture_rect = canvas;
    if (!optionsGiven) {
        const dlls::DocumentApi documents(instance);
        if (const auto stored = documents.readSvg(svg)) {
            out.params = stored->params;
            out.storedGel = stored->gel;
            if (!out.storedGel.empty()) out.gelPath = (fs::path(svgDir) / out.storedGel).string();
            out.fromDocument = true;
            lightApi.validate(out.params);
            return out;
        }
    }
    options.apply(out.params);
    lightApi.validate(out.params);
    out.gelPath = options.gel;
    return out;
}

}  // namespace demo
