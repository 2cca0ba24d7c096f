#include "scene_light.h"

#include "file_io.h"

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

SceneLight defaultSceneLight(const dlls::LightApi &lightApi, const dlls_rect_d &canvas) {
    SceneLight light;
    light.params = lightApi.defaults();
    light.params.texture_rect = canvas;
    return light;
}

namespace {

// The lights of a stored set, their gels named relative to svgDir.
void appendStored(SceneLights &out, const dlls_stored_light_set &set, const std::string &svgDir) {
    for (uint32_t k = 0; k < set.count; ++k) {
        const dlls_stored_set_light &l = set.lights[k];
        SceneLight light;
        light.params = l.params;
        light.name = l.name;
        for (size_t c = 0; c < 3; ++c) light.color[c] = l.color[c];
        light.gelRotationDeg = l.gel_rotation_deg;
        light.storedGel = l.gel;
        if (!light.storedGel.empty())
            light.gelPath = light.storedGel[0] == '#'
                                ? light.storedGel
                                : (fs::path(svgDir) / light.storedGel).string();
        light.fromDocument = true;
        out.lights.push_back(std::move(light));
    }
}

}  // namespace

size_t findLight(const SceneLights &set, const std::string &which, const std::string &option) {
    for (size_t k = 0; k < set.lights.size(); ++k)
        if (!set.lights[k].name.empty() && set.lights[k].name == which) return k;
    if (!which.empty() && which.find_first_not_of("0123456789") == std::string::npos &&
        which.size() < 4) {
        const size_t index = std::stoul(which);
        if (index >= 1 && index <= set.lights.size()) return index - 1;
    }
    throw std::invalid_argument(option + " " + which + ": the scene has " +
                                std::to_string(set.lights.size()) +
                                " light(s); name one by its 1-based index or its name");
}

SceneLights resolveSceneLights(const dlls::Instance &instance, const std::vector<char> &svg,
                               const std::string &svgDir, const dlls_rect_d &canvas,
                               const LightOptions &options, bool addLight) {
    const dlls::LightApi lightApi(instance);
    const dlls::DocumentApi documents(instance);
    SceneLights out;
    bool haveAmbient = false;
    if (!options.lightFiles.empty()) {
        for (const std::string &file : options.lightFiles) {
            const std::vector<char> json = readFileOrStdin(file, 1u << 20);
            dlls_stored_light_set set;
            try {
                set = documents.setFromJson(std::string(json.begin(), json.end()));
            } catch (const dlls::Failure &e) {
                throw std::runtime_error("--light " + file + ": " + e.what());
            }
            if (!haveAmbient)
                for (size_t c = 0; c < 3; ++c) out.ambient[c] = set.ambient[c];
            haveAmbient = true;
            appendStored(out, set, svgDir);
        }
        if (out.lights.size() > DLLS_MAX_LIGHTS)
            throw std::invalid_argument("the --light files hold " +
                                        std::to_string(out.lights.size()) +
                                        " lights; a scene has at most 16");
    } else if (!options.ignoreStored) {
        if (const auto stored = documents.readSvgLights(svg)) {
            for (size_t c = 0; c < 3; ++c) out.ambient[c] = stored->ambient[c];
            appendStored(out, *stored, svgDir);
            out.fromDocument = true;
            haveAmbient = true;
        }
    }
    if (!haveAmbient && !addLight) out.lights.push_back(defaultSceneLight(lightApi, canvas));
    if (!haveAmbient) out.ambient.fill(out.lights.empty() ? 0.2 : out.lights[0].params.ambient);
    if (addLight) {
        if (out.lights.size() >= DLLS_MAX_LIGHTS)
            throw std::invalid_argument("the scene has 16 lights already (the most a set holds)");
        out.lights.push_back(defaultSceneLight(lightApi, canvas));
        out.selected = out.lights.size() - 1;
    } else if (!options.select.empty()) {
        out.selected = findLight(out, options.select, "--select");
    }
    options.applyAmbient(out.ambient);
    if (out.lights.empty()) return out;
    SceneLight &light = out.lights[out.selected];
    options.apply(light.params);
    options.applyColor(light.color);
    options.applyRotation(light.gelRotationDeg);
    if (!options.name.empty()) {
        if (options.name.size() > DLLS_MAX_LIGHT_NAME_BYTES)
            throw std::invalid_argument("--name is longer than 63 bytes");
        for (size_t k = 0; k < out.lights.size(); ++k)
            if (k != out.selected && out.lights[k].name == options.name)
                throw std::invalid_argument("--name " + options.name +
                                            ": another light of the scene has that name");
        light.name = options.name;
    }
    if (!options.gel.empty()) {  // a gel the user names, not the document
        light.gelPath = options.gel;
        light.storedGel.clear();
        light.fromDocument = false;
    }
    for (const SceneLight &l : out.lights) lightApi.validate(l.params);
    return out;
}

dlls::LightSet renderSetOf(const SceneLights &set, const std::vector<dlls_gel> &gels) {
    dlls::LightSet lights;
    lights.ambient = set.ambient;
    for (size_t k = 0; k < set.lights.size(); ++k)
        lights.add(set.lights[k].params, gels[k], set.lights[k].color, set.lights[k].name)
            .gel_rotation_deg = set.lights[k].gelRotationDeg;
    return lights;
}

}  // namespace demo
