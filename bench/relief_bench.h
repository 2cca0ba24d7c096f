// relief_bench.h: what a shaped top costs (data-profile). A generated document of N raised
// rounded blocks with each profile against the same blocks flat, under a soft sun, at preview
// and final: the canvas (the shadow passes walk the field, each cell at its own top; final
// re-tests penumbrae by marching the height field) and the art lit at its tops (a receiver
// per top pixel on the surface, its rays marched from there). Runs are interleaved; ratios
// are within the run.
#pragma once

#include <dlls/cpp/dlls.hpp>

#include <ostream>

namespace bench {

// Writes rows scene,quality,composite,width,height,ms_profiled,ms_flat,ratio: scene
// "blocks-N-PROFILE" for N = 1024 at 1280 x 720 (64 at 320 x 180 when quick). Medians of
// `runs`.
void runRelief(const dlls::Instance &instance, bool quick, int runs, uint32_t threads,
               std::ostream &csv);

}  // namespace bench

namespace bench {

// Writes rows case,measure,quality,error,ms: each level's error on the closed-form cases (a
// tilted plane under a sun, a hemisphere's cap under a sun and under a small lamp, a bevel's
// self-shadow line at a grazing sun), and the render's time. The closed forms are written out
// here again, sharing nothing with the renderer. Quick: draft and preview only.
void runReliefErrors(const dlls::Instance &instance, bool quick, uint32_t threads,
                     std::ostream &csv);

}  // namespace bench
