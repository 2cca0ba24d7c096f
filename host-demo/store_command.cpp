#include "store_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "file_io.h"
#include "plugin_path.h"
#include "scene_light.h"

namespace demo {

void StoreOptions::addTo(CLI::App &command) {
    command_ = &command;
    command.add_option("scene", scene, "the SVG scene")->required();
    command.add_option("-o,--output", output, "write here instead of over SCENE");
    command.add_flag("--add", add,
                     "add a light (the defaults, on the whole canvas, changed by the light "
                     "options) to the stored ones");
    command.add_option("--remove-light", removeLight,
                       "remove one stored light: its 1-based index or its name");
    command.add_flag("--remove", remove, "remove every stored light instead");
    command.add_flag("--print", print, "print the stored lights' JSON instead of writing");
    command.add_flag("--list", list, "list the stored lights, one line each, instead of writing");
    folders.addTo(command);
    light.addTo(command);
    light.addSourceTo(command);
}

namespace {

// A stored name or path as one line shows it: control characters (C0, DEL, C1) as \xNN, so a
// name cannot forge a line or send a terminal escape. (The plugin's JSON reader has already
// refused invalid UTF-8.)
std::string printable(const std::string &s) {
    std::string out;
    char hex[8];
    for (size_t k = 0; k < s.size(); ++k) {
        const auto b = static_cast<unsigned char>(s[k]);
        const bool c1 =
            b == 0xc2 && k + 1 < s.size() && static_cast<unsigned char>(s[k + 1]) < 0xa0;
        if (b < 0x20 || b == 0x7f || c1) {
            for (size_t n = 0; n < (c1 ? 2u : 1u); ++n) {
                std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(s[k + n]));
                out += hex;
            }
            k += c1;
        } else {
            out += s[k];
        }
    }
    return out;
}

// One line per light: index, name, colour, rect, shadow and blur.
void printList(const SceneLights &set) {
    std::printf("ambient %g,%g,%g\n", set.ambient[0], set.ambient[1], set.ambient[2]);
    for (size_t k = 0; k < set.lights.size(); ++k) {
        const SceneLight &l = set.lights[k];
        const dlls_light_params &p = l.params;
        std::printf(
            "%zu %s color %g,%g,%g rect %g,%g,%g,%g shadow-dir %g,%g alpha-s %g "
            "blur %g,%g,%g gel-rotation %g gel %s\n",
            k + 1, l.name.empty() ? "-" : printable(l.name).c_str(), l.color[0], l.color[1],
            l.color[2], p.texture_rect.x, p.texture_rect.y, p.texture_rect.width,
            p.texture_rect.height, p.shadow_dir[0], p.shadow_dir[1], p.alpha_s, p.blur_a, p.blur_b,
            p.blur_angle_deg, l.gelRotationDeg,
            l.storedGel.empty() ? "-" : printable(l.storedGel).c_str());
    }
}

}  // namespace

int StoreOptions::run(const std::string &pluginPath) const {
    std::vector<std::string> modes;
    for (const auto &[given, name] : {std::pair{print, "--print"},
                                      {remove, "--remove"},
                                      {list, "--list"},
                                      {add, "--add"},
                                      {!removeLight.empty(), "--remove-light"}})
        if (given) modes.push_back(name);
    if (modes.size() > 1)
        throw std::invalid_argument(modes[0] + " and " + modes[1] + " are alternatives");
    if ((print || remove || list || !removeLight.empty()) && command_ && light.anyGiven(*command_))
        throw std::invalid_argument(std::string(print    ? "--print"
                                                : remove ? "--remove"
                                                : list   ? "--list"
                                                         : "--remove-light") +
                                    " takes no light options (they would be ignored)");
    if ((print || list) && !output.empty())
        throw std::invalid_argument(std::string(print ? "--print" : "--list") +
                                    " writes no file: drop -o");
    // In place, the document is locked from its read to its replacement (concurrent stores
    // take turns) and a link is followed to the file it names.
    const bool inPlace = !print && !list && output.empty();
    const std::string target =
        print || list ? std::string() : fileBehind(output.empty() ? scene : output);
    std::optional<DocumentLock> lock;
    if (inPlace) lock.emplace(target);
    const std::vector<char> svg = inPlace ? lock->bytes() : readFile(scene);
    const dlls::Plugin plugin(findPlugin(pluginPath));
    const dlls::Instance instance(plugin);
    const dlls::RenderApi api(instance);
    const dlls::DocumentApi documents(instance);
    const std::string svgDir = folders.base(scene);
    if (print) {
        const auto stored = documents.readSvgLights(svg);
        if (!stored) throw std::runtime_error(scene + " stores no light");
        // One white light under a grey ambient prints as one light (what --light and older
        // plugins read); several as the set.
        const dlls_stored_set_light &first = stored->lights[0];
        const bool one = stored->count == 1 && first.color[0] == 1 && first.color[1] == 1 &&
                         first.color[2] == 1 && stored->ambient[1] == stored->ambient[0] &&
                         stored->ambient[2] == stored->ambient[0] && first.name[0] == 0 &&
                         first.gel_rotation_deg == 0;
        if (one) {
            dlls_light_params params = first.params;
            params.ambient = stored->ambient[0];
            std::cout << documents.toJson(dlls::DocumentApi::stored(params, first.gel)) << "\n";
        } else {
            std::cout << documents.toJson(*stored) << "\n";
        }
        return std::cout.flush() ? 0 : 1;
    }
    std::vector<char> result;
    if (remove) {
        result = documents.writeSvgLights(svg, nullptr);
    } else {
        const dlls::Scene sceneHandle =
            api.loadScene(svg.data(), svg.size(), svgDir.c_str(), nullptr, 0, folders.allowed);
        SceneLights set =
            resolveSceneLights(instance, svg, svgDir, api.info(sceneHandle).canvas, light, add);
        if (list) {
            printList(set);
            return std::fflush(stdout) == 0 ? 0 : 1;
        }
        if (!removeLight.empty()) {
            if (!set.fromDocument) throw std::runtime_error(scene + " stores no light");
            set.lights.erase(set.lights.begin() +
                             long(findLight(set, removeLight, "--remove-light")));
        }
        // Gels are named relative to where the document lives: its --base-dir when given (a
        // host storing into a temporary copy), else the folder written to.
        const std::string outDir =
            !folders.baseDir.empty()
                ? svgDir
                : std::filesystem::absolute(output.empty() ? scene : output).parent_path().string();
        dlls_stored_light_set stored = dlls::DocumentApi::emptySet();
        for (size_t c = 0; c < 3; ++c) stored.ambient[c] = set.ambient[c];
        for (const SceneLight &l : set.lights) {
            // An embedded gel ("#id") stays as the document names it.
            const std::string gel = l.gelPath.empty()     ? std::string()
                                    : l.gelPath[0] == '#' ? l.gelPath
                                                          : gelPathForDocument(l.gelPath, outDir);
            dlls_stored_set_light &s = dlls::DocumentApi::add(stored, l.params, gel, l.name);
            for (size_t c = 0; c < 3; ++c) s.color[c] = l.color[c];
            s.gel_rotation_deg = l.gelRotationDeg;
        }
        result = documents.writeSvgLights(svg, &stored);
    }
    writeFileAtomically(target, result);
    return 0;
}

}  // namespace demo
