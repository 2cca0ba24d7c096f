// svg_objects.h: the XML pass over an untrusted SVG (libxml2, never hand-written parsing).
//
// It refuses what librsvg 2.54 does not protect against (svg/svg_safety.h), finds the raised
// objects (data-height / data-elevation, or host overrides by id), gives every object an id, and
// serializes two documents for librsvg: the full one and the flat one (raised objects removed).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io/confined_file.h"
#include "scene/height_profile.h"
#include "scene/svg_object_batches.h"

namespace dlls {

struct HeightOverride {
    std::string id;
    double height = 0;  // 0 makes the element flat
    double elevation = 0;
};

// A host's profile for an element by id, replacing its data-profile.
struct ProfileOverride {
    std::string id;
    HeightProfile profile;
};

// The lights an object's attribute names.
struct LightList {
    bool allLights = true;
    std::vector<std::string> names;  // when !allLights (empty: none)
    bool includes(const std::string &light) const {
        if (allLights) return true;
        for (const std::string &n : names)
            if (!light.empty() && n == light) return true;
        return false;
    }
};

struct SvgObject {
    std::string id;       // as the document names it (or assigned when it has none)
    std::string layerId;  // what librsvg draws it by (id, unless librsvg cannot look that up)
    double elevation = 0, height = 0;  // occupies z up to elevation + height (flat top)
    HeightProfile profile;             // data-profile: the top's shape (flat by default)
    double opacity = 1;                // effective opacity: transmits 1 - opacity
    // data-transmittance="#rrggbb" (or "#rgb"): what the object lets through per channel,
    // linear (after sRGB decoding), in place of 1 - opacity; tinted false without it.
    bool tinted = false;
    std::array<double, 3> transmittance{0, 0, 0};
    // data-casts / data-receives: the lights (by name) it casts shadows for / receives light
    // from ("none": no light); allLights when the attribute is absent.
    LightList casts, receives;
    // A filter applies to it (its own, an ancestor's, a descendant's, or a style sheet's):
    // librsvg computes a filter over its whole region for every draw, however little of it
    // is asked for.
    bool filtered = false;
};

// A flat element that receives only the lights its data-receives names (a region of the
// canvas: its coverage masks the other lights).
struct SvgRegion {
    std::string id, layerId;
    LightList receives;
};

struct SvgDocuments {
    std::string full;    // every element, raised objects carrying ids (only with regions)
    std::string flat;    // raised objects removed
    // The objects in small documents (scene/svg_object_batches.h), to draw one at a time: as
    // they are (their art) and at full opacity with their ancestors (their shapes: occluder
    // masks, ink bounds).
    SvgObjectBatches objectBatches, shapeBatches;
    std::vector<SvgObject> objects;   // in document order
    std::vector<SvgRegion> regions;   // flat elements with data-receives, in document order
    std::string preserveAspectRatio;  // the root's (empty when absent)
};

// Raised objects are each rasterized; their number is capped (documented), and so is the
// number of data-receives regions (each is drawn for every light that skips it).
inline constexpr size_t kMaxRaisedObjects = 100000;
inline constexpr size_t kMaxReceiveRegions = 4096;

// Runs the safety pass (svg/svg_safety.h; files: where the document's references resolve),
// then finds the objects. Throws Error(Parse | Limit | InvalidArgument | ...) naming what was
// wrong.
SvgDocuments prepareSvg(std::span<const uint8_t> svg, const std::vector<HeightOverride> &overrides,
                        const Confinement &files,
                        const std::vector<ProfileOverride> &profiles = {});

}  // namespace dlls
