// progressive.cpp: RenderState::advance, the time-budgeted progressive scheduler.
#include "render/state/render_state.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "render/base/footprint.h"
#include "render/sampling/irradiance.h"
#include "render/state/render_state_internal.h"
#include "render/unshadowed/coarse_taps.h"
#include "render/unshadowed/geometry_field.h"

namespace dlls {

using namespace render_state_detail;

PassReport RenderState::advance(const RenderInputs &in, float *out, int64_t rowFloats,
                                WorkCounters &work) {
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
    sync(in, work, GelStart::FirstLook);
    if (!converged_) {
        ++pass_;
        // A unit starts only when the last unit of its kind would still end before the
        // deadline (the first unit of a pass always runs), so a pass overshoots its budget by
        // at most the misjudgement of one unit, not by a whole unit.
        // Storing E0 (the second pass over one light) counts as this pass's first unit.
        const bool wasStored = e0_->unshadowed.materialised();
        unshadowedFor(in, true);
        bool first = wasStored || !e0_->unshadowed.materialised();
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
            return fine_.exists() && (!coarse_.active() || coarse_.passes() < kPreviewPasses);
        };
        if (previewPending()) {
            const int have = coarse_.active() ? coarse_.passes() : 0;
            const double rest = coarsePassMicros_ * (kPreviewPasses - have);
            const bool overruns = coarsePassMicros_ > 0 && now() + double(int64_t(rest)) > deadline;
            const int target = have == 0 && overruns ? 1 : kPreviewPasses;
            if (have == 0 || fits(rest)) {
                double micros = 0;
                timed(micros, [&] { addHardPasses(coarse_, in, target, work); });
                coarsePassMicros_ = micros / (target - have);
            }
            first = false;
        }
        // The rest waits for the whole preview (the passes show it until they classify).
        if (!previewPending()) {
            // 2. The full-resolution gel filter, band by band, in place of the preview's coarser
            // one (before any penumbra sample, whose weights it gives).
            while (gelIsStandIn() && fits(gelUnitMicros_))
                timed(gelUnitMicros_, [&] { refineGel(in, work); });
            if (!gelIsStandIn() && !fine_.exists()) converged_ = true;  // E0 is the whole answer
            if (!gelIsStandIn() && fine_.exists()) {
                // 3. Full-resolution passes to classify penumbrae (shown once all are in), then
                // the classification, a unit of its own (it dilates and indexes the region).
                auto classifyReady = [&] {
                    return fine_.active() && fine_.passes() >= kClassifyPasses;
                };
                while (!penumbra_.classified() &&
                       fits(classifyReady() ? classifyMicros_ : hardPassMicros_)) {
                    if (classifyReady()) {
                        timed(classifyMicros_, [&] { classify(in); });
                        converged_ = penumbra_.empty();
                        continue;
                    }
                    // Passes differ in cost (their emitter points move the shadows): the
                    // estimate is the costliest of this set so far.
                    const bool firstOfSet = !fine_.active();
                    double micros = 0;
                    timed(micros, [&] {
                        addHardPasses(fine_, in, fine_.active() ? fine_.passes() + 1 : 1, work);
                    });
                    hardPassMicros_ = firstOfSet ? micros : std::max(hardPassMicros_, micros);
                }
                // 4. Penumbra samples in small batches.
                while (penumbra_.classified() && !converged_ && fits(batchMicros_))
                    timed(batchMicros_, [&] {
                        samplePenumbra(in, progressiveCap(in), int(kBatchSampleBudget), true, work);
                        converged_ = penumbra_.converged();
                    });
            }
        }
    }
    const UnshadowedImage &e0 = unshadowedFor(in, false);
    const double writeStart = now();
    write(in, e0, out, rowFloats);
    writeMicros_ = now() - writeStart;
    return report();
}

}  // namespace dlls
