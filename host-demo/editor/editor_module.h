// editor_module.h: the editor lives in its own module, libdlls-demo-editor.so, so that every
// other dlls-demo command starts without GTK (about 20 libraries and 20 ms of relocations per
// process). `dlls-demo edit` loads it from beside the executable or from ../lib/dlls.
#pragma once

#include <string>

#include "editor/editor.h"

namespace demo {

inline constexpr const char *kEditorModule = "libdlls-demo-editor.so";
inline constexpr const char *kEditorEntry = "dlls_demo_run_editor";
inline constexpr int kEditorModuleVersion = 1;

// The module's entry: runs the editor; on failure returns non-zero with a message in `error`
// (nothing is thrown across the boundary).
using EditorEntry = int (*)(int version, const EditorOptions *options, std::string *error);

// Loads the module and runs the editor. Throws std::runtime_error when the module cannot be
// loaded or the editor cannot start.
int runEditorModule(const EditorOptions &options);

}  // namespace demo
