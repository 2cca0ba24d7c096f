#include "scene_light.h"

#include "file_io.h"

#include <filesystem>
#include <optional>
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
                       const std::vector<char> &svg, const std::string &svgDir,
                       const std::vector<std::string> &allowedDirs) {
    if (light.fromDocument) {
        if (light.storedGel.empty()) return dlls::Gel();
        if (light.storedGel[0] == '#')
            return api.loadEmbeddedGel(svg.data(), svg.size(), light.storedGel.substr(1));
        return api.loadStoredGel(svgDir, light.storedGel, allowedDirs);
    }
    return light.gelPath.empty() ? dlls::Gel() : api.loadGel(light.gelPath);
}

SceneLight resolveSceneLight(const dlls::Instance &instance, const std::vector<char> &svg,
                             const std::string &svgDir, const dlls_rect_d &canvas,
                             const LightOptions &options) {
    const dlls::LightApi lightApi(instance);
    const dlls::DocumentApi documents(instance);
    SceneLight out;
    out.params = lightApi.defaults();
    out.params.texture_rect = canvas;
    std::optional<dlls_stored_light> base;
    if (!options.lightFile.empty()) {
        const std::vector<char> json = readFileOrStdin(options.lightFile, 1u << 20);
        try {
            base = documents.fromJson(std::string(json.begin(), json.end()));
        } catch (const dlls::Failure &e) {
            throw std::runtime_error("--light " + options.lightFile + ": " + e.what());
        }
    } else if (!options.ignoreStored) {
        base = documents.readSvg(svg);
    }
    if (base) {
        out.params = base->params;
        out.storedGel = base->gel;
        if (!out.storedGel.empty())
            out.gelPath = out.storedGel[0] == '#' ? out.storedGel
                                                  : (fs::path(svgDir) / out.storedGel).string();
        out.fromDocument = true;
    }
    options.apply(out.params);
    if (!options.gel.empty()) {  // a gel the user names, not the document
        out.gelPath = options.gel;
        out.storedGel.clear();
        out.fromDocument = false;
    }
    lightApi.validate(out.params);
    return out;
}

}  // namespace demo
