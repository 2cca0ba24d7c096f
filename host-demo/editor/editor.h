// editor.h: `dlls-demo edit SCENE.svg`, a GTK 3 window that edits the light on the canvas.
//
// The lit canvas fills the window (pan: middle button or drag on empty canvas; zoom: wheel
// about the pointer); the light's handles come from dlls.edit/1 and are drawn with the SDK's
// Cairo helper. While a handle is dragged every frame is a preview-quality pass of one
// accumulator; when the pointer rests, passes continue up to the resting quality (final by
// default) until converged. A status line shows the quality, the pass, its time and the light.
//
// Keys: Ctrl+S save the light into the SVG, Ctrl+E export the lit design as PNG, Ctrl+Z
// undo, 1-4 resting quality (draft, preview, final, reference), O overlay on/off, F fit,
// Esc cancel a drag, H over a raised object cycle its top's profile (flat, bevel, round,
// dome, plane), J vary it (a bevel's width, a plane's direction; editor/profile_editor.h).
// With --trace the editor prints one JSON line per event on stdout (frames with handle
// positions, saves, exports, profiles), for tests and scripts.
#pragma once

#include <string>

namespace demo {

struct EditorOptions {
    std::string scene;
    std::string pluginPath;
    std::string saveTo;    // default: the scene itself
    std::string exportTo;  // default: SCENE without .svg + ".png"
    int width = 960, height = 640;
    bool trace = false;
};

// Runs the editor until its window closes. Throws on set-up failure (bad scene, no display).
int runEditor(const EditorOptions &options);

}  // namespace demo
