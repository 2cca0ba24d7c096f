// dlls-demo: the demo host. Its command line is a contract (other projects' tests drive it):
//
//   dlls-demo render SCENE.svg -o OUT.png [--irradiance OUT.exr] [light] [quality] [--scale S |
//   --dpi D] dlls-demo light [light] --json       prints the derived 3-D light as JSON dlls-demo
//   store SCENE.svg [light] [-o OUT.svg] [--remove] [--print]
//                                        the light stored in the SVG's metadata
//   dlls-demo edit SCENE.svg             the interactive editor (GTK 3)
//
// render and store start from the light stored in the SVG (or --light FILE); light options
// change only the fields they name.
// Every failure prints one line on stderr and exits non-zero.
#include <CLI/CLI.hpp>
#include <dlls/cpp/dlls.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "cli_numbers.h"
#include "editor/editor_module.h"
#include "light_help.h"
#include "light_json.h"
#include "light_options.h"
#include "plugin_path.h"
#include "render_command.h"
#include "store_command.h"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

int runLight(const std::string &pluginPath, const demo::LightOptions &options, bool json) {
    const dlls::Plugin plugin(demo::findPlugin(pluginPath));
    const dlls::Instance instance(plugin);
    const dlls::LightApi light(instance);
    dlls_light_params params = light.defaults();
    options.apply(params);
    if (!options.ambient.empty()) params.ambient = demo::parseNumber(options.ambient, "--ambient");
    const dlls_light_derived derived = light.derive(params);
    const auto description = demo::lightToJson(params, derived);
    if (json) {
        std::cout << description.dump(2) << "\n";
    } else {
        std::cout << "emitter: " << description["emitter_kind"].get<std::string>() << "\n"
                  << "omega_l: " << description["omega_l"].dump() << "\n"
                  << "gel_center: " << description["gel_center"].dump() << "\n"
                  << "gel_size: " << description["gel_size"].dump() << "\n"
                  << "center_irradiance_paper: " << description["center_irradiance_paper"] << "\n";
    }
    return std::cout.flush() ? 0 : kExitFailure;
}

size_t editDistance(const std::string &a, const std::string &b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// "unknown option '--qualty' for render (did you mean '--quality'?)" for the first option the
// command does not have, or "" when every option is known (CLI11's message is used then).
std::string unknownOption(const CLI::App &app, int argc, char **argv) {
    const CLI::App *command = &app;
    for (int i = 1; i < argc; ++i)
        for (const CLI::App *sub : app.get_subcommands({}))
            if (sub->get_name() == argv[i]) command = sub;
    std::vector<std::string> names;
    for (const CLI::App *scope : {&app, command})
        for (const CLI::Option *o : scope->get_options())
            for (const std::string &n : o->get_lnames()) names.push_back("--" + n);
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0) continue;
        arg = arg.substr(0, arg.find('='));
        if (std::find(names.begin(), names.end(), arg) != names.end()) continue;
        std::string best;
        size_t distance = 3;  // suggest only near misses (two edits at most)
        for (const std::string &n : names)
            if (const size_t d = editDistance(arg, n); d < distance) {
                distance = d;
                best = n;
            }
        std::string where = command == &app ? "" : " for " + command->get_name();
        return "unknown option '" + arg + "'" + where +
               (best.empty() ? "" : " (did you mean '" + best + "'?)");
    }
    return "";
}

// What each option takes, as --help shows it (the values are parsed as text, with their own
// messages, so CLI11 would otherwise show every one as TEXT).
void nameOptionTypes(CLI::App &app) {
    static const std::pair<const char *, const char *> kTypes[] = {
        {"scene", "FILE"},
        {"output", "FILE"},
        {"light-map", "FILE"},
        {"irradiance", "FILE"},
        {"gel", "FILE"},
        {"light", "FILE"},
        {"save-to", "FILE"},
        {"export", "FILE"},
        {"plugin", "FILE"},
        {"base-dir", "DIR"},
        {"allow-dir", "DIR"},
        {"depth", "8|16"},
        {"tile", "INT"},
        {"samples", "INT"},
        {"seed", "INT"},
        {"threads", "INT"},
        {"width", "INT"},
        {"height", "INT"},
        {"scale", "NUMBER"},
        {"dpi", "NUMBER"},
        {"alpha-s", "NUMBER"},
        {"alpha-e", "NUMBER"},
        {"gel-height", "NUMBER"},
        {"intensity", "NUMBER"},
        {"gel-rotation", "DEGREES"},
        {"region", "X,Y,W,H"},
        {"rect", "X,Y,W,H"},
        {"shadow-dir", "DX,DY"},
        {"blur", "KA,KB[,DEG]"},
        {"ambient", "A|R,G,B"},
        {"color", "R,G,B"},
        {"quality", "draft|preview|final|reference"},
        {"normalize", "exact|paper"},
        {"select", "N|NAME"},
        {"size", "WxH"},
        {"name", "NAME"},
        {"profile", "ID=SHAPE"}};
    auto name = [](CLI::App &scope) {
        for (CLI::Option *o : scope.get_options()) {
            const std::string key =
                o->get_lnames().empty() ? o->get_name(true) : o->get_lnames().front();
            for (const auto &[option, type] : kTypes)
                if (key == option && o->get_type_size() != 0) o->type_name(type);
        }
    };
    name(app);
    for (CLI::App *sub : app.get_subcommands({})) name(*sub);
}

}  // namespace

int main(int argc, char **argv) {
    CLI::App app{"dlls-demo: renders SVG scenes lit by a Dual-Layer Light Source"};
    app.require_subcommand(1);
    std::string pluginPath;
    app.add_option("--plugin", pluginPath,
                   "the plugin module (default: $DLLS_PLUGIN, $DLLS_PLUGIN_PATH, the install "
                   "folder, beside me)");
    app.set_version_flag("--version", [&] {
        std::string text = "dlls-demo " DLLS_DEMO_VERSION " (ABI headers " +
                           std::to_string(DLLS_ABI_VERSION_MAJOR) + "." +
                           std::to_string(DLLS_ABI_VERSION_MINOR) + "." +
                           std::to_string(DLLS_ABI_VERSION_PATCH) + ")";
        try {
            const dlls::Plugin plugin(demo::findPlugin(pluginPath));
            text += "\nplugin " + std::string(plugin.entry().plugin_id) + " " +
                    plugin.entry().plugin_version + " (ABI " +
                    dlls::versionString(plugin.entry().abi_version) + ") at " +
                    demo::findPlugin(pluginPath);
        } catch (const dlls::Failure &f) {
            text += "\nplugin: " + std::string(f.what());
        }
        return text;
    });

    CLI::App *renderCommand = app.add_subcommand("render", "render a lit SVG scene to PNG");
    demo::RenderOptions renderOptions;
    renderOptions.addTo(*renderCommand);

    CLI::App *storeCommand =
        app.add_subcommand("store", "store a light in the SVG (or print or remove it)");
    demo::StoreOptions storeOptions;
    storeOptions.addTo(*storeCommand);

    CLI::App *editCommand = app.add_subcommand("edit", "edit the light on the canvas (GTK 3)");
    demo::EditorOptions editorOptions;
    std::string editSize = "960x640";
    editCommand->add_option("scene", editorOptions.scene, "the SVG scene")->required();
    editCommand->add_option("--save-to", editorOptions.saveTo,
                            "Ctrl+S writes here (default: SCENE)");
    editCommand->add_option("--export", editorOptions.exportTo, "Ctrl+E writes this PNG");
    editCommand->add_option("--size", editSize, "canvas area WxH in pixels (default 960x640)");
    editCommand->add_flag("--trace", editorOptions.trace, "print one JSON line per event");

    CLI::App *lightCommand = app.add_subcommand("light", "print the derived 3-D light");
    demo::LightOptions lightOptions;
    lightOptions.addTo(*lightCommand);
    bool json = false;
    lightCommand->add_flag("--json", json, "print JSON");

    nameOptionTypes(app);

    // Name an unknown command instead of CLI11's "A subcommand is required".
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--plugin") {
            ++i;
            continue;
        }
        if (arg.rfind("-", 0) == 0) continue;
        const auto commands =
            app.get_subcommands([&](const CLI::App *c) { return c->get_name() == arg; });
        if (commands.empty()) {
            std::string best;
            size_t distance = 3;  // near misses only (two edits at most)
            for (const CLI::App *c : app.get_subcommands({}))
                if (const size_t d = editDistance(arg, c->get_name()); d < distance) {
                    distance = d;
                    best = c->get_name();
                }
            std::fprintf(stderr, "dlls-demo: error: unknown command '%s' (%s)\n", arg.c_str(),
                         best.empty() ? "expected: render, store, edit or light"
                                      : ("did you mean '" + best + "'?").c_str());
            return kExitUsage;
        }
        break;
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp &e) {
        demo::describeLightOptionsFromPlugin(app, argc, argv);
        return app.exit(e);
    } catch (const CLI::CallForAllHelp &e) {
        demo::describeLightOptionsFromPlugin(app, argc, argv);
        return app.exit(e);
    } catch (const CLI::CallForVersion &e) {
        return app.exit(e);
    } catch (const CLI::ParseError &e) {
        if (const std::string unknown = unknownOption(app, argc, argv); !unknown.empty()) {
            std::fprintf(stderr, "dlls-demo: error: %s\n", unknown.c_str());
            return kExitUsage;
        }
        std::string message = e.what();
        for (char &c : message)
            if (c == '\n') c = ' ';
        std::fprintf(stderr, "dlls-demo: error: %s\n", message.c_str());
        return kExitUsage;
    }

    try {
        if (lightCommand->parsed()) return runLight(pluginPath, lightOptions, json);
        if (renderCommand->parsed()) return renderOptions.run(pluginPath);
        if (storeCommand->parsed()) return storeOptions.run(pluginPath);
        if (editCommand->parsed()) {
            const auto size = demo::parseList(editSize, "--size", 2, 2, 'x');
            if (!(size[0] >= 64 && size[1] >= 64 && size[0] <= 8192 && size[1] <= 8192))
                throw std::invalid_argument("--size must be WxH within 64..8192, got '" + editSize +
                                            "'");
            editorOptions.width = int(size[0]);
            editorOptions.height = int(size[1]);
            editorOptions.pluginPath = pluginPath;
            return demo::runEditorModule(editorOptions);
        }
    } catch (const std::invalid_argument &e) {
        std::fprintf(stderr, "dlls-demo: error: %s\n", e.what());
        return kExitUsage;
    } catch (const dlls::Failure &e) {
        std::fprintf(stderr, "dlls-demo: error: %s\n", e.what());
        return kExitFailure;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "dlls-demo: error: %s\n", e.what());
        return kExitFailure;
    }
    return kExitFailure;
}
