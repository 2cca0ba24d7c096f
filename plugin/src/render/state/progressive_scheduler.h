// progressive_scheduler.h: progressive refinement's time-budgeted passes over one light's
// RenderState. Each pass does units of work until its budget is spent (at least one unit),
// in a fixed sequence: the preview's coarse passes (1, or all 8), the full-resolution gel
// filter band by band, 16 full-resolution passes and the classification, then batches of
// penumbra samples until every tile's error estimate is below its target. Only the grouping of
// units into passes depends on timing, so the converged image does not.
#pragma once

#include <cstdint>

#include "render/base/render_inputs.h"
#include "render/base/work_counters.h"

namespace dlls {

class RenderState;

class ProgressiveScheduler {
  public:
    // One bounded pass over `state` (its public steps); writes the current estimate.
    PassReport pass(RenderState &state, const RenderInputs &in, float *out, int64_t rowFloats,
                    WorkCounters &work);

  private:
    // Wall time of the last unit of each kind (to keep passes within budget). (A kind not yet
    // timed is assumed to take 10 ms.)
    double hardPassMicros_ = 1e4, batchMicros_ = 1e4, writeMicros_ = 0, gelUnitMicros_ = 1e4,
           classifyMicros_ = 1e4;
    double coarsePassMicros_ = 0;  // per preview pass (0 until timed: the first preview is whole)
};

}  // namespace dlls
