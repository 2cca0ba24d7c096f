#include "scene_light.h"

#include <filesystem>

namespace demo {

namespace fs = std::filesystem;

std::string gelPathForDocument(const std::string &gel, const std::string &svgDir) {
    if (gel.empty()) return gel;
    const fs::path absolute = fs::absolute(gel).lexically_normal();
    const fs::path relative = absolute.lexically_relative(fs::absolute(svgDir).lexically_normal());
    if (!relative.empty() && *relative.begin() != "..") return relative.generic_string();
    return absolute.generic_string();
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
            if (!out.storedGel.empty()) {
                const fs::path gel(out.storedGel);
                out.gelPath = (gel.is_absolute() ? gel : fs::path(svgDir) / gel).string();
            }
            out.fromDocument = true;
            lightApi.validate(out.params);
            return out;
        }
    }
    options.apply(out.params);
    lightApi.validate(out.params);
    out.gelPath = options.gel;
    out.storedGel = gelPathForDocument(options.gel, svgDir);
    return out;
}

}  // namespace demo
