// penumbra_sums.h: the running sums of one penumbra pixel's samples (final and progressive).
//
//   R_c = sum f_c G V / sum f_c G    over the pixel's samples so far
//
// Samples alternate between two halves by index parity (even, odd), so the estimate at N and
// its halves are at hand; the ratio at the last power of two is kept to estimate the error
// from its change (render_state.cpp).
#pragma once

#include <array>

#include "image/gel.h"

namespace dlls {

struct PenumbraSums {
    struct Half {
        double fgv[3];  // sum f G V per channel
        double fg[3];   // sum f G
    };
    Half half[2];         // even and odd samples
    double lastRatio[3];  // the ratio at the last power of two (16, 32, 64, ...)

    void clear() { *this = PenumbraSums{}; }
    // Sample n with gel-geometry weight fg and visibility v per channel.
    void add(int n, const Rgb &fg, const std::array<double, 3> &v) {
        Half &h = half[n & 1];
        for (int c = 0; c < 3; ++c) {
            h.fgv[c] += fg[c] * v[size_t(c)];
            h.fg[c] += fg[c];
        }
    }
    double weight(int c) const { return half[0].fg[c] + half[1].fg[c]; }
    double visibleWeight(int c) const { return half[0].fgv[c] + half[1].fgv[c]; }
};

}  // namespace dlls
