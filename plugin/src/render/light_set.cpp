#include "render/light_set.h"

#include <algorithm>

#include "core/error.h"
#include "core/parallel.h"
#include "core/uninitialized.h"
#include "render/reference_level.h"

namespace dlls {
namespace {

// The reports of the set's lights as one.
void mergeReport(PassReport &total, const PassReport &light, bool first) {
    total.pass = std::max(total.pass, light.pass);
    total.hardPasses += light.hardPasses;
    total.penumbraSamples = std::max(total.penumbraSamples, light.penumbraSamples);
    total.penumbraPixels += light.penumbraPixels;
    total.estimatedError = std::max(total.estimatedError, light.estimatedError);
    total.converged = (first || total.converged) && light.converged;
    total.pixelSamples = std::max(total.pixelSamples, light.pixelSamples);
}

bool isWhite(const RgbFactor &c) {
    return c[0] == 1 && c[1] == 1 && c[2] == 1;
}

// Renders the set light by light: the first straight into `out` (scaled by its colour unless
// white), each later one into a scratch window added to `out` times its colour. renderOne(k,
// inputs, target, targetRowFloats, counters) renders light k.
template <typename RenderOne>
PassReport sumLights(const RenderInputs &common, std::span<const SetLight> lights, float *out,
                     int64_t rowFloats, WorkCounters &work, std::vector<WorkCounters> *perLight,
                     RenderOne &&renderOne) {
    const TileWindow &win = common.window;
    const int w = win.x1 - win.x0, h = win.y1 - win.y0;
    if (perLight) perLight->assign(lights.size(), WorkCounters{});
    PassReport total;
    if (lights.empty()) {
        for (int j = 0; j < h; ++j) std::fill_n(out + int64_t(j) * rowFloats, size_t(w) * 3, 0.0f);
        total.converged = true;
        return total;
    }
    UninitializedVector<float> scratch;
    const double share = 1.0 / double(lights.size());
    for (size_t k = 0; k < lights.size(); ++k) {
        RenderInputs in = common;
        in.light = lights[k].light;
        in.gel = lights[k].gel;
        if (common.progress) {
            const double lo = double(k) * share;
            in.progress = [&common, lo, share](double f) {
                return common.progress(lo + f * share);
            };
        }
        const bool first = k == 0;
        if (!first && scratch.empty()) scratch.resize(size_t(w) * h * 3);
        float *target = first ? out : scratch.data();
        const int64_t targetRow = first ? rowFloats : int64_t(w) * 3;
        WorkCounters counters;
        mergeReport(total, renderOne(k, in, target, targetRow, counters), first);
        work += counters;
        if (perLight) (*perLight)[k] = counters;
        const RgbFactor &c = lights[k].color;
        if (first && isWhite(c)) continue;
        const float cr = float(c[0]), cg = float(c[1]), cb = float(c[2]);
        parallelTiles(
            {0, 0, 1, h}, 32, common.threads,
            [&](const TileWindow &t) {
                for (int j = t.y0; j < t.y1; ++j) {
                    float *o = out + int64_t(j) * rowFloats;
                    if (first) {
                        for (int i = 0; i < w; ++i) {
                            o[i * 3] *= cr;
                            o[i * 3 + 1] *= cg;
                            o[i * 3 + 2] *= cb;
                        }
                        continue;
                    }
                    const float *e = scratch.data() + int64_t(j) * w * 3;
                    for (int i = 0; i < w; ++i) {
                        o[i * 3] += cr * e[i * 3];
                        o[i * 3 + 1] += cg * e[i * 3 + 1];
                        o[i * 3 + 2] += cb * e[i * 3 + 2];
                    }
                }
            },
            nullptr);
    }
    return total;
}

}  // namespace

PassReport renderLightSet(const RenderInputs &common, std::span<const SetLight> lights,
                          Quality level, float *out, int64_t rowFloats, WorkCounters &work,
                          std::vector<WorkCounters> *perLight) {
    return sumLights(
        common, lights, out, rowFloats, work, perLight,
        [&](size_t, const RenderInputs &in, float *target, int64_t row, WorkCounters &counters) {
            if (level == Quality::Reference) return renderReference(in, target, row, counters);
            RenderState state;  // this call's alone
            PassReport report = state.renderLevel(in, level, target, row, counters);
            report.converged = true;
            return report;
        });
}

PassReport LightSetAccumulator::renderPass(const RenderInputs &common,
                                           std::span<const SetLight> lights, Quality ceiling,
                                           float *out, int64_t rowFloats, WorkCounters &work,
                                           std::vector<WorkCounters> *perLight) {
    // Match the lights to the kept states: by name, or by position when unnamed.
    std::vector<Slot> slots;
    slots.reserve(lights.size());
    for (size_t k = 0; k < lights.size(); ++k) {
        std::string key(1, lights[k].name.empty() ? '#' : '=');
        key += lights[k].name.empty() ? std::to_string(k) : lights[k].name;
        auto it = std::find_if(slots_.begin(), slots_.end(),
                               [&](const Slot &s) { return s.state && s.key == key; });
        if (it != slots_.end()) {
            slots.push_back(std::move(*it));
        } else {
            slots.push_back({key, std::make_unique<RenderState>(), false});
        }
    }
    slots_ = std::move(slots);
    // Lights that converged at their last pass keep a sliver of the budget (they only write,
    // unless a gesture changed them: then they do one unit now and share fully next pass).
    const int busy = int(
        std::count_if(slots_.begin(), slots_.end(), [](const Slot &s) { return !s.converged; }));
    const int budget = common.passBudgetMicros;
    return sumLights(
        common, lights, out, rowFloats, work, perLight,
        [&](size_t k, const RenderInputs &in, float *target, int64_t row, WorkCounters &counters) {
            Slot &slot = slots_[k];
            RenderInputs mine = in;
            mine.passBudgetMicros = slot.converged ? 1 : std::max(1, budget / std::max(1, busy));
            // Final refines to its own level's count (with or without blur).
            if (ceiling == Quality::Final && mine.sampleCap == 0)
                mine.sampleCap = defaultSamples(Quality::Final, in.light.hasBlur());
            PassReport report;
            if (ceiling <= Quality::Preview) {
                report = slot.state->renderLevel(mine, ceiling, target, row, counters);
                report.converged = true;
            } else {
                report = slot.state->advance(mine, target, row, counters);
            }
            slot.converged = report.converged;
            return report;
        });
}

}  // namespace dlls
