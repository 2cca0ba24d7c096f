#include "light_help.h"

#include <dlls/cpp/dlls.hpp>

#include <cstdio>

#include "plugin_path.h"

namespace demo {
namespace {

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::string unitText(const char *unit) {
    const std::string u = unit;
    if (u == "canvas") return " (canvas units)";
    if (u == "deg") return " (degrees)";
    return u.empty() ? "" : " (" + u + ")";
}

// "alpha_s" for a scalar row; "width" for texture_rect.width.
std::string shortName(const dlls_light_field_info &row) {
    const std::string name = row.name;
    const size_t dot = name.rfind('.');
    return dot == std::string::npos ? name : name.substr(dot + 1);
}

std::string valueText(const dlls_light_field_info &row, double v) {
    if (row.flags & DLLS_FIELD_CHOICE) {
        std::string choices = row.choices;
        for (double k = 0; k < v; ++k) choices = choices.substr(choices.find('|') + 1);
        return choices.substr(0, choices.find('|'));
    }
    return number(v);
}

}  // namespace

std::string jsonKeyOfOption(const std::string &longName) {
    if (longName == "rect") return "texture_rect";
    std::string key = longName;
    for (char &c : key)
        if (c == '-') c = '_';
    return key;
}

std::string describeFields(const std::vector<dlls_light_field_info> &rows, bool withDefault) {
    if (rows.empty()) return "";
    std::string text;
    if (rows[0].flags & DLLS_FIELD_CHOICE) {
        text = rows[0].choices;
    } else {
        // Runs of rows with one domain and unit: "x, y: |v| <= 1e+15 (canvas units)".
        for (size_t k = 0; k < rows.size();) {
            size_t end = k + 1;
            while (end < rows.size() && std::string(rows[end].domain) == rows[k].domain &&
                   std::string(rows[end].unit) == rows[k].unit)
                ++end;
            std::string names;
            for (size_t i = k; i < end && rows.size() > 1; ++i)
                names += (names.empty() ? "" : ", ") + shortName(rows[i]);
            text += (text.empty() ? "" : "; ") + (names.empty() ? "" : names + ": ") +
                    rows[k].domain + unitText(rows[k].unit);
            k = end;
        }
    }
    if (!withDefault) return text;
    std::string defaults;
    for (const auto &row : rows)
        defaults += (defaults.empty() ? "" : ",") + valueText(row, row.default_value);
    return text + " (default " + defaults + ")";
}

void describeLightOptions(CLI::App &app, const std::vector<dlls_light_field_info> &fields) {
    for (CLI::Option *option : app.get_options()) {
        if (option->get_lnames().empty()) continue;
        const std::string key = jsonKeyOfOption(option->get_lnames()[0]);
        std::vector<dlls_light_field_info> rows;
        for (const auto &f : fields)
            if (key == f.json_key) rows.push_back(f);
        if (rows.empty()) continue;
        const std::string own = option->get_description();
        const bool ownDefault = own.find("default") != std::string::npos;
        option->description(own + "; " + describeFields(rows, !ownDefault));
    }
    for (CLI::App *command : app.get_subcommands({})) describeLightOptions(*command, fields);
}

void describeLightOptionsFromPlugin(CLI::App &app, int argc, char **argv) {
    std::string pluginPath;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--plugin" && i + 1 < argc) pluginPath = argv[i + 1];
        if (arg.rfind("--plugin=", 0) == 0) pluginPath = arg.substr(9);
    }
    try {
        const dlls::Plugin plugin(findPlugin(pluginPath));
        const dlls::Instance instance(plugin);
        describeLightOptions(app, dlls::LightFieldsApi(instance).fields());
    } catch (const std::exception &) {
        // An older or missing plugin: the help without its domains.
    }
}

}  // namespace demo
