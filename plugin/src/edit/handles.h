// handles.h: where a light's on-canvas handles are, and which one a pointer is over.
//
// All handles derive from the light parameters and the host's view: the rectangle's corners
// and edges (turned with the gel), a rotation handle beyond its top edge (dlls.edit/2), the shadow
// handle at the end of the shadow an object of the reference height casts from the texture centre
// (length h_ref tan(theta), docs/design.md, "The light, from canvas gestures"), the blur ellipse's
// axis ends (kept a few screen pixels out so a zero blur stays grabbable), an alpha_e slider under
// the rectangle and a gel-height stem pointing up the screen.
#pragma once

#include <array>
#include <cstdint>

#include "edit/affine.h"
#include "light/light_params.h"

namespace dlls {

enum class Handle : uint32_t {
    None = 0,
    RectMove,
    TopLeft,
    TopRight,
    BottomRight,
    BottomLeft,
    Top,
    Right,
    Bottom,
    Left,
    Shadow,
    BlurA,
    BlurB,
    AlphaE,
    GelHeight,
    GelRotate,  // dlls.edit/2 only
};
inline constexpr int kHandleCount = 16;
inline constexpr int kHandleCountV1 = 15;  // dlls.edit/1's handles (without GelRotate)

struct EditOptions {
    double referenceHeight = 20;
    double automaticGelHeight = 100;  // shown when the gel height is 0 (automatic)
    double minGelHeight = 0;          // a gel-height drag stays at or above this
    double gelHeightStemScale = 0.5;  // canvas units of stem per unit of gel height
    double minHandleDistancePx = 14;
    double sliderOffsetPx = 22;
    double minRectSizePx = 4;
    double maxAlphaE = 0.9;
    // The gel-rotation handle, this far beyond the rectangle's top edge (screen pixels); false:
    // no such handle (dlls.edit/1).
    bool rotationHandle = false;
    double rotationHandleOffsetPx = 26;
};
void validateEditOptions(const EditOptions &options);

struct Overlay {
    struct Entry {
        bool visible = false;
        Point2 canvas;
    };
    std::array<Entry, kHandleCount> handles;  // indexed by Handle
    Point2 center;
    std::array<Point2, 4> corners;  // clockwise from top-left, canvas units
    double shadowLength = 0, shadowAngleDeg = 0, referenceHeight = 0;
    double blurA = 0, blurB = 0, blurAngleDeg = 0;
    Point2 sliderStart, sliderEnd;  // alpha_e = 0 and max_alpha_e
    double gelHeight = 0;
    double gelRotationDeg = 0;
};

// Throws Error(InvalidArgument) for invalid parameters, options or view.
Overlay layoutOverlay(const LightParams &params, const EditOptions &options,
                      const Affine &screenFromCanvas);

// The handle under pointerScreen: the nearest point handle within tolerancePx, else a
// rectangle edge within tolerancePx, else the inside of the rectangle, else None.
Handle hitTest(const LightParams &params, const EditOptions &options,
               const Affine &screenFromCanvas, Point2 pointerScreen, double tolerancePx);

// Unit vectors of the blur ellipse's axes on the canvas.
Vector2 blurAxisA(double angleDeg);
Vector2 blurAxisB(double angleDeg);
// Canvas direction of "up the screen", unit length.
Vector2 screenUpOnCanvas(const Affine &screenFromCanvas);

}  // namespace dlls
