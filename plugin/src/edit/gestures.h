// gestures.h: a handle drag as a pure function of where it started and where the pointer is.
//
// The pointer's displacement since the drag began (mapped to the canvas) moves the grabbed
// handle from where it was; the parameters follow from the handle's new position. Nothing
// depends on intermediate pointer positions, so a host can replay, cancel or undo a drag by
// keeping `start`. Results are always valid parameters: degenerate drags are clamped.
#pragma once

#include <cstdint>

#include "edit/handles.h"

namespace dlls {

enum Modifier : uint32_t {
    kModifierShift = 1u << 0,  // corners: keep aspect; move: one axis; angles (shadow, blur,
                               // gel rotation): 15-degree steps
    kModifierAlt = 1u << 1,    // corners and edges: about the centre; blur a: both axes
};

struct DragStart {
    Handle handle = Handle::None;
    LightParams start;
    EditOptions options;
    Affine screenFromCanvas;
    Point2 pointerStart;  // screen pixels
};

// Throws Error(InvalidArgument) for an invalid start, handle or pointer.
LightParams dragTo(const DragStart &drag, Point2 pointerScreen, uint32_t modifiers);

}  // namespace dlls
