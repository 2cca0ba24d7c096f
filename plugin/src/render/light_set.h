// light_set.h: several lights in one render.
//
//   E = sum_i c_i E_i
//
// Each E_i is rendered by the level's own path (render_state.h, reference_level.h) with its
// own gel, shadows and caches; c_i is the light's linear RGB colour. Lights are summed in
// their order, so the result is as deterministic as each E_i (tiling, threads). The ambient is
// not part of E: the composite applies it once for the set.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/uninitialized.h"
#include "render/state/render_state.h"

namespace dlls {

struct SetLight {
    Light light;
    std::shared_ptr<const Gel> gel;  // null: white
    RgbFactor color{1, 1, 1};        // linear; multiplies E_i
    std::string name;                // unique within the set, or empty
    // [optional] The objects this light sees (instead of the call's).
    std::shared_ptr<const OccluderSet> occluders, coarseOccluders;
    // Coloured shadows (the light's objects are tinted): those objects transmitting each
    // channel alone, fine and coarse (RenderInputs::channelOccluders). Null: grey shadows.
    std::array<std::shared_ptr<const OccluderSet>, 3> channelOccluders, channelCoarseOccluders;
    // [optional] Per window pixel (row-major, tight): the coverage of the objects that receive
    // none of this light; its E is multiplied by 1 - coverage there.
    std::shared_ptr<const std::vector<float>> unlit;
    // [optional] Per scene object: true when its own top receives none of this light
    // (lightArt composites).
    std::shared_ptr<const std::vector<bool>> unlitObjects;
};

// One call at `level` (each light's path as for a single light; `common`'s light and gel are
// ignored). perLight, when given, receives each light's own counters (summed into work too).
PassReport renderLightSet(const RenderInputs &common, std::span<const SetLight> lights,
                          Quality level, float *out, int64_t rowFloats, WorkCounters &work,
                          std::vector<WorkCounters> *perLight = nullptr);

// Progressive refinement of a set: one RenderState per light, matched from call to call by
// name (by position for unnamed lights), so a gesture on one light re-renders only that one;
// the others keep every cache and sample, and while it refines they are not even re-written (their
// sum is kept; a draft or preview frame then differs from the lights summed in order by the
// rounding of the order, and a converged image, or a pass with nothing changed, is the in-order
// sum bit for bit). Busy lights share a pass's time budget.
class LightSetAccumulator {
  public:
    // ceiling Draft or Preview: that level, converged in one pass; Final or Reference: one
    // bounded progressive pass, penumbra samples up to common.sampleCap (0: final's default
    // per light, or the reference's refinement to its error target).
    PassReport renderPass(const RenderInputs &common, std::span<const SetLight> lights,
                          Quality ceiling, float *out, int64_t rowFloats, WorkCounters &work,
                          std::vector<WorkCounters> *perLight = nullptr);

  private:
    // Which light a kept state belongs to: its name, or (unnamed) its position.
    struct SlotKey {
        bool named;
        std::string name;
        size_t position;
        bool operator==(const SlotKey &) const = default;
    };
    struct Slot {
        SlotKey key;
        std::unique_ptr<RenderState> state;
        bool converged = false;        // at its last pass
        std::optional<SetLight> last;  // the light of its last pass
        PassReport report;             // and what that pass reported
    };
    // What a resting light's image depends on besides the light.
    struct View {
        uint64_t occluders;  // OccluderSet::id(), 0: none
        double ox, oy, scale;
        int x0, y0, x1, y1;
        uint64_t seed;
        int sampleCap;
        Quality ceiling;
        bool operator==(const View &) const;
    };
    std::vector<Slot> slots_;
    std::optional<View> view_;
    // The sum of the resting lights (restingKeys_, in order), while others refine.
    UninitializedVector<float> restingSum_, scratch_;
    std::vector<SlotKey> restingKeys_;
};

}  // namespace dlls
