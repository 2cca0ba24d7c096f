#include "render/state/progressive_scheduler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "render/base/footprint.h"
#include "render/sampling/irradiance.h"
#include "render/state/render_state.h"
#include "render/state/render_state_internal.h"
#include "render/unshadowed/coarse_taps.h"
#include "render/unshadowed/geometry_field.h"

namespace dlls {

using namespace render_state_detail;

PassReport ProgressiveScheduler::pass(RenderState &s, const RenderInputs &in, float *out,
                                      int64_t rowFloats, WorkCounters &work) {
    using GelStart = RenderState::GelStart;
    // Each pass does units of work until its time budget is spent (at least one unit), so a
    // pass stays bounded whatever the scene costs per unit. Only the grouping into passes
    // depends on timing: every unit continues a fixed sequence (hard passes, per-pixel
    // samples in order, stopping decisions at powers of two), so the converged image does not.
    const auto now = [&] { return in.clock ? in.clock() : steadyMicros(); };
    const double start = now();
    // Until a write is timed, assume 2.5 ns per window pixel (measured: 4.7-5 ms at 1080p).
    const double windowPixels =
        double(in.window.x1 - in.window.x0) * double(in.window.y1 - in.window.y0);
    const double writeEstimate = writeMicros_ > 0 ? writeMicros_ : 0.0025 * windowPixels;
    const double deadline = start + double(in.passBudgetMicros - int64_t(writeEstimate));
    s.sync(in, work, GelStart::FirstLook);
    if (!s.converged()) {
        s.beginPass();
        // A unit starts only when the last unit of its kind would still end before the
        // deadline (the first unit of a pass always runs), so a pass overshoots its budget by
        // at most the misjudgement of one unit, not by a whole unit.
        // Storing E0 (the second pass over one light) counts as this pass's first unit.
        const bool wasStored = s.unshadowedStored();
        s.storeUnshadowed(in);
        bool first = wasStored || !s.unshadowedStored();
        auto fits = [&](double unitMicros) {
            const bool ok = first || now() + double(int64_t(unitMicros)) <= deadline;
            first = false;
            return ok;
        };
        auto timed = [&](double &unitMicros, auto &&unit) {
            const double t0 = now();
            unit();
            unitMicros = now() - t0;
        };
        // 1. The preview first (what a drag shows). Partial sets of hard passes are not
        // monotone in error (one central pass can beat three), so a pass shows 1 or all 8.
        // When the 8 would not end within the budget (at the last preview's cost per pass),
        // this pass shows the central one (the draft's) and the next completes the preview.
        // (A pass that has already stored E0 completes the preview only if it fits.)
        auto previewPending = [&] {
            return s.fineLayer().exists() &&
                   (!s.coarseLayer().active() || s.coarseLayer().passes() < kPreviewPasses);
        };
        if (previewPending()) {
            const int have = s.coarseLayer().active() ? s.coarseLayer().passes() : 0;
            const double rest = coarsePassMicros_ * (kPreviewPasses - have);
            const bool overruns = coarsePassMicros_ > 0 && now() + double(int64_t(rest)) > deadline;
            const int target = have == 0 && overruns ? 1 : kPreviewPasses;
            if (have == 0 || fits(rest)) {
                double micros = 0;
                timed(micros, [&] { s.addCoarsePasses(in, target, work); });
                coarsePassMicros_ = micros / (target - have);
            }
            first = false;
        }
        // The rest waits for the whole preview (the passes show it until they classify).
        if (!previewPending()) {
            // 2. The full-resolution gel filter, band by band, in place of the preview's coarser
            // one (before any penumbra sample, whose weights it gives).
            while (s.gelIsStandIn() && fits(gelUnitMicros_))
                timed(gelUnitMicros_, [&] { s.refineGel(in, work); });
            if (!s.gelIsStandIn() && !s.fineLayer().exists())
                s.markConverged(true);  // E0 is the whole answer
            if (!s.gelIsStandIn() && s.fineLayer().exists()) {
                // 3. Full-resolution passes to classify penumbrae (shown once all are in), then
                // the classification, a unit of its own (it dilates and indexes the region).
                auto classifyReady = [&] {
                    return s.fineLayer().active() && s.fineLayer().passes() >= kClassifyPasses;
                };
                while (!s.penumbra().classified() &&
                       fits(classifyReady() ? classifyMicros_ : hardPassMicros_)) {
                    if (classifyReady()) {
                        timed(classifyMicros_, [&] { s.classify(in); });
                        s.markConverged(s.penumbra().empty());
                        continue;
                    }
                    // Passes differ in cost (their emitter points move the shadows): the
                    // estimate is the costliest of this set so far.
                    const bool firstOfSet = !s.fineLayer().active();
                    double micros = 0;
                    timed(micros, [&] {
                        s.addFinePasses(in, s.fineLayer().active() ? s.fineLayer().passes() + 1 : 1,
                                        work);
                    });
                    hardPassMicros_ = firstOfSet ? micros : std::max(hardPassMicros_, micros);
                }
                // 4. Penumbra samples in small batches.
                while (s.penumbra().classified() && !s.converged() && fits(batchMicros_))
                    timed(batchMicros_, [&] {
                        s.samplePenumbra(in, progressiveCap(in), int(kBatchSampleBudget), true,
                                         work);
                        s.markConverged(s.penumbra().converged());
                    });
            }
        }
    }
    const UnshadowedImage &e0 = s.currentUnshadowed(in);
    const double writeStart = now();
    s.write(in, e0, out, rowFloats);
    writeMicros_ = now() - writeStart;
    return s.report();
}

}  // namespace dlls
