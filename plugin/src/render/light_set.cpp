#include "render/light_set.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "core/parallel.h"
#include "render/levels/quality_levels.h"

namespace dlls {
namespace {

// The reports of the set's lights as one (total starts converged).
void mergeReport(PassReport &total, const PassReport &light) {
    total.pass = std::max(total.pass, light.pass);
    total.hardPasses += light.hardPasses;
    total.penumbraSamples = std::max(total.penumbraSamples, light.penumbraSamples);
    total.penumbraPixels += light.penumbraPixels;
    total.estimatedError = std::max(total.estimatedError, light.estimatedError);
    total.converged = total.converged && light.converged;
    total.pixelSamples = std::max(total.pixelSamples, light.pixelSamples);
}

bool isWhite(const RgbFactor &c) {
    return c[0] == 1 && c[1] == 1 && c[2] == 1;
}

// out (rows rowFloats apart) *= c, or += c e (e a tight window), per channel.
void scaleRows(float *out, int64_t rowFloats, int w, int h, const RgbFactor &c, int threads) {
    const float cr = float(c[0]), cg = float(c[1]), cb = float(c[2]);
    parallelTiles(
        {0, 0, 1, h}, 32, threads,
        [&](const TileWindow &t) {
            for (int j = t.y0; j < t.y1; ++j) {
                float *o = out + int64_t(j) * rowFloats;
                for (int i = 0; i < w; ++i) {
                    o[i * 3] *= cr;
                    o[i * 3 + 1] *= cg;
                    o[i * 3 + 2] *= cb;
                }
            }
        },
        nullptr);
}

// out (rows rowFloats apart) *= 1 - coverage (a tight window).
void unlightRows(float *out, int64_t rowFloats, const std::vector<float> &coverage, int w, int h,
                 int threads) {
    parallelTiles(
        {0, 0, 1, h}, 32, threads,
        [&](const TileWindow &t) {
            for (int j = t.y0; j < t.y1; ++j) {
                float *o = out + int64_t(j) * rowFloats;
                const float *c = coverage.data() + int64_t(j) * w;
                for (int i = 0; i < w; ++i) {
                    if (c[i] == 0) continue;
                    const float keep = 1 - c[i];
                    for (int q = 0; q < 3; ++q) o[i * 3 + q] *= keep;
                }
            }
        },
        nullptr);
}

void addRows(float *out, int64_t rowFloats, const float *e, int w, int h, const RgbFactor &c,
             int threads) {
    const float cr = float(c[0]), cg = float(c[1]), cb = float(c[2]);
    parallelTiles(
        {0, 0, 1, h}, 32, threads,
        [&](const TileWindow &t) {
            for (int j = t.y0; j < t.y1; ++j) {
                float *o = out + int64_t(j) * rowFloats;
                const float *s = e + int64_t(j) * w * 3;
                for (int i = 0; i < w; ++i) {
                    o[i * 3] += cr * s[i * 3];
                    o[i * 3 + 1] += cg * s[i * 3 + 1];
                    o[i * 3 + 2] += cb * s[i * 3 + 2];
                }
            }
        },
        nullptr);
}

// Renders lights[order[0]], lights[order[1]], ... and sums them: the first straight into `out`
// (scaled by its colour unless white; or added to what `out` holds when `accumulate`), each
// later one into `scratch` (a tight window) added to `out` times its colour. renderOne(k,
// inputs, target, targetRowFloats, counters) renders light k. With no lights, out is zero
// (unless accumulate).
template <typename RenderOne>
PassReport sumLights(const RenderInputs &common, std::span<const SetLight> lights,
                     const std::vector<size_t> &order, bool accumulate, float *out,
                     int64_t rowFloats, UninitializedVector<float> &scratch, WorkCounters &work,
                     std::vector<WorkCounters> *perLight, RenderOne &&renderOne) {
    const TileWindow &win = common.window;
    const int w = win.x1 - win.x0, h = win.y1 - win.y0;
    PassReport total;
    total.converged = true;
    if (order.empty()) {
        if (!accumulate)
            for (int j = 0; j < h; ++j)
                std::fill_n(out + int64_t(j) * rowFloats, size_t(w) * 3, 0.0f);
        return total;
    }
    const double share = 1.0 / double(order.size());
    for (size_t n = 0; n < order.size(); ++n) {
        const size_t k = order[n];
        RenderInputs in = common;
        in.light = lights[k].light;
        in.gel = lights[k].gel;
        if (lights[k].occluders) {
            in.occluders = lights[k].occluders;
            in.coarseOccluders = lights[k].coarseOccluders;
        }
        in.channelOccluders = lights[k].channelOccluders;
        in.channelCoarseOccluders = lights[k].channelCoarseOccluders;
        if (common.progress) {
            const double lo = double(n) * share;
            in.progress = [&common, lo, share](double f) {
                return common.progress(lo + f * share);
            };
        }
        const bool direct = n == 0 && !accumulate;
        if (!direct && scratch.size() < size_t(w) * h * 3) scratch.resize(size_t(w) * h * 3);
        float *target = direct ? out : scratch.data();
        const int64_t targetRow = direct ? rowFloats : int64_t(w) * 3;
        WorkCounters counters;
        mergeReport(total, renderOne(k, in, target, targetRow, counters));
        work += counters;
        if (perLight) (*perLight)[k] += counters;
        if (lights[k].unlit && lights[k].unlit->size() == size_t(w) * h)
            unlightRows(target, targetRow, *lights[k].unlit, w, h, common.threads);
        const RgbFactor &c = lights[k].color;
        if (direct) {
            if (!isWhite(c)) scaleRows(out, rowFloats, w, h, c, common.threads);
        } else {
            addRows(out, rowFloats, scratch.data(), w, h, c, common.threads);
        }
    }
    return total;
}

std::vector<size_t> allOf(size_t n) {
    std::vector<size_t> order(n);
    for (size_t k = 0; k < n; ++k) order[k] = k;
    return order;
}

bool sameLight(const SetLight &a, const SetLight &b) {
    return a.light.params == b.light.params && a.light.gelHeight == b.light.gelHeight &&
           a.gel == b.gel && a.color == b.color && a.name == b.name && a.occluders == b.occluders &&
           a.coarseOccluders == b.coarseOccluders && a.channelOccluders == b.channelOccluders &&
           a.channelCoarseOccluders == b.channelCoarseOccluders && a.unlit == b.unlit;
}

}  // namespace

PassReport renderLightSet(const RenderInputs &common, std::span<const SetLight> lights,
                          Quality level, float *out, int64_t rowFloats, WorkCounters &work,
                          std::vector<WorkCounters> *perLight) {
    if (perLight) perLight->assign(lights.size(), WorkCounters{});
    UninitializedVector<float> scratch;
    return sumLights(
        common, lights, allOf(lights.size()), false, out, rowFloats, scratch, work, perLight,
        [&](size_t, const RenderInputs &in, float *target, int64_t row, WorkCounters &counters) {
            RenderState state;
            PassReport report = renderLevel(state, in, level, target, row, counters);
            report.converged = true;
            return report;
        });
}

bool LightSetAccumulator::View::operator==(const View &o) const {
    return occluders == o.occluders && ox == o.ox && oy == o.oy && scale == o.scale && x0 == o.x0 &&
           y0 == o.y0 && x1 == o.x1 && y1 == o.y1 && seed == o.seed && sampleCap == o.sampleCap &&
           ceiling == o.ceiling;
}

PassReport LightSetAccumulator::renderPass(const RenderInputs &common,
                                           std::span<const SetLight> lights, Quality ceiling,
                                           float *out, int64_t rowFloats, WorkCounters &work,
                                           std::vector<WorkCounters> *perLight) {
    // Match the lights to the kept states: by name, or by position when unnamed.
    std::vector<Slot> slots;
    slots.reserve(lights.size());
    for (size_t k = 0; k < lights.size(); ++k) {
        const bool named = !lights[k].name.empty();
        const SlotKey key{named, lights[k].name, named ? 0 : k};
        auto it = std::find_if(slots_.begin(), slots_.end(),
                               [&](const Slot &s) { return s.state && s.key == key; });
        if (it != slots_.end()) {
            slots.push_back(std::move(*it));
        } else {
            Slot slot;
            slot.key = key;
            slot.state = std::make_unique<RenderState>();
            slots.push_back(std::move(slot));
        }
    }
    slots_ = std::move(slots);
    const View view{common.occluders ? common.occluders->id() : 0,
                    common.grid.origin.x,
                    common.grid.origin.y,
                    common.grid.scale,
                    common.window.x0,
                    common.window.y0,
                    common.window.x1,
                    common.window.y1,
                    common.seed,
                    common.sampleCap,
                    ceiling};
    const bool sameView = view_ && *view_ == view;
    view_ = view;
    // Resting lights: unchanged since a pass that converged them, in this view. Their sum is
    // kept while others refine (a drag on one light then writes that light only); once every
    // light rests, the image is summed in the lights' order again, so the converged image
    // does not depend on the history of gestures.
    std::vector<size_t> resting, busy;
    for (size_t k = 0; k < lights.size(); ++k) {
        const Slot &s = slots_[k];
        const bool rests = sameView && s.converged && s.last && sameLight(*s.last, lights[k]);
        (rests ? resting : busy).push_back(k);
    }
    const int budget = common.passBudgetMicros;
    auto renderOne = [&](size_t k, const RenderInputs &in, float *target, int64_t row,
                         WorkCounters &counters) {
        Slot &slot = slots_[k];
        RenderInputs mine = in;
        // Lights that converged at their last pass keep a sliver of the budget (they only
        // write, unless a gesture changed them: then they do one unit now, and share fully
        // from the next pass on).
        mine.passBudgetMicros =
            slot.converged ? 1 : std::max(1, budget / std::max<int>(1, int(busy.size())));
        // Final refines to its own level's count (with or without blur).
        if (ceiling == Quality::Final)
            mine.sampleCap = levelSamples(Quality::Final, in.light.hasBlur(), mine.sampleCap);
        PassReport report;
        if (ceiling <= Quality::Preview) {
            report = renderLevel(*slot.state, mine, ceiling, target, row, counters);
            report.converged = true;
        } else {
            report = slot.state->advance(mine, target, row, counters);
        }
        slot.converged = report.converged;
        slot.last = lights[k];
        slot.report = report;
        return report;
    };
    if (perLight) perLight->assign(lights.size(), WorkCounters{});
    const TileWindow &win = common.window;
    const int w = win.x1 - win.x0, h = win.y1 - win.y0;
    if (resting.empty() || busy.empty()) {
        restingSum_.clear();
        restingKeys_.clear();
        return sumLights(common, lights, allOf(lights.size()), false, out, rowFloats, scratch_,
                         work, perLight, renderOne);
    }
    std::vector<SlotKey> keys;
    for (size_t k : resting) keys.push_back(slots_[k].key);
    PassReport total;
    total.converged = true;
    if (keys != restingKeys_) {
        // (Resting lights only write: this is a pass over the image per light, once.)
        restingSum_.resize(size_t(w) * h * 3);
        total = sumLights(common, lights, resting, false, restingSum_.data(), int64_t(w) * 3,
                          scratch_, work, perLight, renderOne);
        restingKeys_ = std::move(keys);
    } else {
        for (size_t k : resting) mergeReport(total, slots_[k].report);
    }
    parallelTiles(
        {0, 0, 1, h}, 32, common.threads,
        [&](const TileWindow &t) {
            for (int j = t.y0; j < t.y1; ++j)
                std::memcpy(out + int64_t(j) * rowFloats, restingSum_.data() + int64_t(j) * w * 3,
                            size_t(w) * 12);
        },
        nullptr);
    const PassReport moving =
        sumLights(common, lights, busy, true, out, rowFloats, scratch_, work, perLight, renderOne);
    mergeReport(total, moving);
    // Draft and preview frames (a drag) keep the kept sum: they differ from the lights summed in
    // order by the rounding of the order alone; the next pass with nothing changed sums in order.
    if (!total.converged || ceiling <= Quality::Preview) return total;
    // Every light rests now: the converged image in the lights' order (each only writes).
    restingSum_.clear();
    restingKeys_.clear();
    return sumLights(common, lights, allOf(lights.size()), false, out, rowFloats, scratch_, work,
                     perLight, renderOne);
}

}  // namespace dlls
