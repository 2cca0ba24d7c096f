// many_lights_bench.h: what many lights over many objects cost. Sixteen lights (soft lamps, each
// its own direction) at 256 x 192 over N small raised squares of coloured glass against the same
// squares grey, and over N flat data-receives regions (each receiving one of the lights) against
// the same document without data-receives: the rows of lights x objects x channels, and of
// lights x regions.
#pragma once

#include <dlls/cpp/dlls.hpp>

#include <ostream>

namespace bench {

// Appends rows to the glass CSV (scene,quality,width,height,ms_tinted,ms_grey,ratio): scene
// "many-lights-tinted-N" (ms_tinted: glass, ms_grey: grey) and "many-lights-regions-N"
// (ms_tinted: with the regions, ms_grey: without), at preview and final; N is 4096, or 256
// when quick. Medians of `runs`.
void runManyLights(const dlls::Instance &instance, bool quick, int runs, uint32_t threads,
                   std::ostream &csv);

}  // namespace bench
