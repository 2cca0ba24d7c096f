// The editor module's one exported function (editor_module.h).
#include "editor/editor_module.h"

#include <exception>

extern "C" __attribute__((visibility("default"))) int dlls_demo_run_editor(
    int version, const demo::EditorOptions *options, std::string *error) {
    if (version != demo::kEditorModuleVersion) {
        *error = "the editor module is from another build of dlls-demo";
        return -1;
    }
    try {
        return demo::runEditor(*options);
    } catch (const std::exception &e) {
        *error = e.what();
        return -1;
    }
}
