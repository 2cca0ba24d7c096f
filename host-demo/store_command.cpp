#include "store_command.h"

#include <filesystem>
#include <iostream>

#include "file_io.h"
#include "plugin_path.h"
#include "scene_light.h"

namespace demo {

void StoreOptions::addTo(CLI::App &command) {
    command_ = &command;
    command.add_option("scene", scene, "the SVG scene")->required();
    command.add_option("-o,--output", output, "write here instead of over SCENE");
    command.add_flag("--remove", remove, "remove the stored light instead");
    command.add_flag("--print", print, "print the stored light's JSON instead of writing");
    folders.addTo(command);
    light.addTo(command);
    light.addSourceTo(command);
}

int StoreOptions::run(const std::string &pluginPath) const {
    if (print && remove) throw std::invalid_argument("--print and --remove are alternatives");
    if ((print || remove) && command_ && light.anyGiven(*command_))
        throw std::invalid_argument(std::string(print ? "--print" : "--remove") +
                                    " takes no light options (they would be ignored)");
    if (print && !output.empty()) throw std::invalid_argument("--print writes no file: drop -o");
    const std::vector<char> svg = readFile(scene);
    const dlls::Plugin plugin(findPlugin(pluginPath));
    const dlls::Instance instance(plugin);
    const dlls::RenderApi api(instance);
    const dlls::DocumentApi documents(instance);
    const std::string svgDir = folders.base(scene);
    if (print) {
        const auto stored = documents.readSvg(svg);
        if (!stored) throw std::runtime_error(scene + " stores no light");
        std::cout << documents.toJson(*stored) << "\n";
        return std::cout.flush() ? 0 : 1;
    }
    std::vector<char> result;
    if (remove) {
        result = documents.writeSvg(svg, nullptr);
    } else {
        const dlls::Scene sceneHandle =
            api.loadScene(svg.data(), svg.size(), svgDir.c_str(), nullptr, 0, folders.allowed);
        // Gels are named relative to where the document lives: its --base-dir when given (a
        // host storing into a temporary copy), else the folder written to.
        const std::string outDir =
            !folders.baseDir.empty()
                ? svgDir
                : std::filesystem::absolute(output.empty() ? scene : output).parent_path().string();
        const SceneLight sceneLight =
            resolveSceneLight(instance, svg, svgDir, api.info(sceneHandle).canvas, light);
        // An embedded gel ("#id") stays as the document names it.
        const std::string gel = sceneLight.gelPath.empty() ? std::string()
                                : sceneLight.gelPath[0] == '#'
                                    ? sceneLight.gelPath
                                    : gelPathForDocument(sceneLight.gelPath, outDir);
        const dlls_stored_light stored = dlls::DocumentApi::stored(sceneLight.params, gel);
        result = documents.writeSvg(svg, &stored);
    }
    writeFileAtomically(output.empty() ? scene : output, result);
    return 0;
}

}  // namespace demo
