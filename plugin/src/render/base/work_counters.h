// work_counters.h: what a render did, counted (so tests can assert "no shadow work here" or
// "this gesture re-filtered no gel" without timing anything).
#pragma once

#include <cstdint>

namespace dlls {

struct WorkCounters {
    uint64_t tilesShaded = 0;      // 32 x 32 output tiles inside the light's footprint
    uint64_t tilesSkipped = 0;     // tiles outside it (written as zero light, no work)
    uint64_t shadowTiles = 0;      // tiles inside some object's shadow sweep
    uint64_t hardPasses = 0;       // hard-shadow passes accumulated (emitter points)
    uint64_t shadowSweeps = 0;     // per-object sheared sweep tables built
    uint64_t shadowRays = 0;       // exact segment tests against one object
    uint64_t penumbraPixels = 0;   // pixels that received stochastic penumbra samples
    uint64_t penumbraSamples = 0;  // those samples
    uint64_t rasterizations = 0;   // SVG rasterizations (occluder masks, art layers)
    uint64_t gelFilterings = 0;    // gel resampled onto the pixel grid
    uint64_t blurFilterings = 0;   // of those, convolved with the blur ellipse

    // (A light set's counters are its lights' summed.)
    WorkCounters &operator+=(const WorkCounters &o) {
        tilesShaded += o.tilesShaded;
        tilesSkipped += o.tilesSkipped;
        shadowTiles += o.shadowTiles;
        hardPasses += o.hardPasses;
        shadowSweeps += o.shadowSweeps;
        shadowRays += o.shadowRays;
        penumbraPixels += o.penumbraPixels;
        penumbraSamples += o.penumbraSamples;
        rasterizations += o.rasterizations;
        gelFilterings += o.gelFilterings;
        blurFilterings += o.blurFilterings;
        return *this;
    }
};

}  // namespace dlls
