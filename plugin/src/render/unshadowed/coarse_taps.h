// coarse_taps.h: bilinear taps from output pixels to a grid `factor` times coarser, whose cell a
// sits at output pixel coordinate (a + 1/2) factor - 1/2 (the preview's shadow layer, a coarse
// gel filter's cells). Computed once per output column: every row shares them.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace dlls {

struct CoarseTaps {
    std::vector<int> cell;      // left cell, relative to cellLo
    std::vector<float> weight;  // of the right cell, in [0, 1]
};

// Taps of output columns [x0, x1); left cells clamped to [cellLo, cellHi - 2].
inline CoarseTaps coarseTaps(int x0, int x1, int factor, int cellLo, int cellHi) {
    CoarseTaps taps;
    for (int i = x0; i < x1; ++i) {
        const double x = (i + 0.5) / factor - 0.5;
        const int a = std::clamp(int(std::floor(x)), cellLo, cellHi - 2);
        taps.cell.push_back(a - cellLo);
        taps.weight.push_back(float(std::clamp(x - a, 0.0, 1.0)));
    }
    return taps;
}

}  // namespace dlls
