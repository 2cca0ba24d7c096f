// shadow_sweep.h: one object's hard shadow for one ray slope, queried in O(1) per pixel.
//
// For parallel rays of slope sigma (canvas units per unit height) a receiver point p is in
// the shadow of an object occupying [z0, z1] iff the segment {p + z sigma : z in [z0, z1]}
// meets its mask. Shearing the mask so that lines of slope sigma become rows (an integer
// shift per column: no resampling) turns every such segment into a run of one row, and a row
// prefix count answers "does the run contain an inside cell" with two loads, for any
// segment length and for floating objects alike. The digital line stays within one mask
// cell of the true one; the final and progressive levels re-test penumbra and edge pixels
// exactly (scene/occluders.h), so only draft and preview carry that error.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "render/shadows/sweep_buffers.h"
#include "scene/occluders.h"

namespace dlls {

class ShadowSweep {
  public:
    // relevant: [optional] the canvas rectangle the queried segments stay in.
    // buffers: [optional] storage to build the table in (taken; see release()).
    ShadowSweep(const OccluderMask &mask, Vector2 slope, const Rect *relevant = nullptr,
                SweepBuffers *buffers = nullptr);
    // Gives the table's storage back for the next sweep (this sweep is then empty).
    void release(SweepBuffers &buffers) {
        if (prefix_.capacity() > 0) buffers.tables[0] = std::move(prefix_);
    }

    // True when the segment p + z sigma, z in [z0, z1], meets the mask.
    bool hits(Point2 p, double z0, double z1) const {
        float v = 1;
        hitRow(p.x, 0, p.y, 1, z0, z1, 0.0f, &v);
        return v == 0;
    }

    // Row form of hits() for n receiver points p_q = (x0 + q dx, y), q = 0..n-1: multiplies
    // v[q] by `transmittance` where the segment hits. Coordinates advance incrementally.
    void hitRow(double x0, double dx, double y, int n, double z0, double z1, float transmittance,
                float *v) const {
        double qx = (x0 - origin_.x) * scale_, qy = (y - origin_.y) * scale_;
        double dqx = dx * scale_, dqy = 0;
        if (transposed_) {
            std::swap(qx, qy);
            std::swap(dqx, dqy);
        }
        const double line0 = qy - qx * slopeRatio_, dLine = dqy - dqx * slopeRatio_;
        const double a0 = qx + std::min(z0 * step_, z1 * step_);
        const double b0 = qx + std::max(z0 * step_, z1 * step_);
        // Clip q to where the line index is in range and the run meets the columns: both are
        // linear in q, so the pixels that can hit form one interval.
        double qLo = 0, qHi = n;
        auto clip = [&](double c0, double dc, double lo, double hi) {  // lo <= c0 + q dc <= hi
            if (dc == 0) {
                if (!(c0 >= lo && c0 <= hi)) qHi = -1;
                return;
            }
            double t0 = (lo - c0) / dc, t1 = (hi - c0) / dc;
            if (t0 > t1) std::swap(t0, t1);
            qLo = std::max(qLo, std::floor(t0) - 1);
            qHi = std::min(qHi, std::ceil(t1) + 1);
        };
        clip(line0, dLine, kMin_, kMin_ + lines_);
        clip(a0, dqx, -1e300, columnOffset_ + columns_ + 0.5);
        clip(b0, dqx, columnOffset_ - 1.5, 1e300);
        // In [0, n] before the cast (a far or degenerate light gives huge or NaN bounds).
        const int first = int(qLo > 0 ? std::min(qLo, double(n)) : 0.0);
        const int last = int(qHi < n ? std::max(qHi, 0.0) : double(n));
        for (int q = first; q < last; ++q) {
            if (v[q] == 0) continue;
            const double line = line0 + q * dLine;
            const int k = floorToInt(line) - kMin_;
            if (unsigned(k) >= unsigned(lines_)) continue;
            const double lo = a0 + q * dqx, hi = b0 + q * dqx;
            // The columns the run meets (column c spans [c, c + 1)).
            int c0 = floorToInt(lo), c1 = floorToInt(hi);
            c0 = std::max(c0 - columnOffset_, 0);
            c1 = std::min(c1 - columnOffset_, columns_ - 1);
            if (c0 > c1) continue;
            const uint16_t *row = &prefix_[size_t(k) * (columns_ + 1)];
            if (row[c1 + 1] != row[c0]) v[q] *= transmittance;
        }
    }

  private:
    // floor() for |v| < 2^31 without a libm call (the baseline x86-64 has no roundsd).
    Point2 origin_;
    double scale_ = 1;
    bool transposed_ = false;  // lines run mostly along y: columns are mask rows
    double step_ = 0;          // sweep-axis cells per unit height
    double slopeRatio_ = 0;    // cross-axis / sweep-axis
    int columns_ = 0, lines_ = 0, kMin_ = 0;
    int columnOffset_ = 0;  // first mask column (sweep axis) the table holds
    SweepTable prefix_;     // per line, count of inside cells before each column
};

}  // namespace dlls
