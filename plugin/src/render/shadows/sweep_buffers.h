// sweep_buffers.h: table storage a sweep takes when it is built and gives back when its pass is
// done, so the next pass's sweeps (a drag rebuilds them every frame) reuse warm pages instead of
// faulting in and zero-filling fresh ones.
#pragma once

#include <array>
#include <cstdint>

#include "core/uninitialized.h"

namespace dlls {

using SweepTable = UninitializedVector<uint16_t>;  // every entry a sweep reads is written

struct SweepBuffers {
    std::array<SweepTable, 4> tables;  // ShadowSweep: the first; RadialSweep: one per face
};

}  // namespace dlls
