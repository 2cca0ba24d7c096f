// radial_sweep.h: one object's hard shadow for one emitter point at finite distance,
// queried in O(1) per pixel: the central-projection twin of ShadowSweep.
//
// With alpha_e > 0 the rays of one emitter point fan out: the ray from receiver point p
// reaches q(z) = c + (p - c)(1 - z a) at height z, where c is the canvas point under the
// emitter point and a = alpha_e / h. Every segment therefore lies on the line through c and
// p, on p's side of c. Resampling the mask on the four "faces" around c (the cone where x or
// y dominates, with coordinates s = minor / major, constant along each such line, and
// t = |major|, linear along it) makes every segment a run of one row, and a row prefix count
// answers "does the run meet the shape" with two loads, for any length. Rows are spaced so
// that neighbouring lines stay within one mask cell of each other at the far end of the
// face and samples half a cell apart along each line; nearest-cell resampling adds half a
// cell, so the answer is within about two cells of the exact test (the sheared sweep: one),
// and the final and progressive levels re-test penumbra and edge pixels exactly.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "render/shadows/sweep_buffers.h"
#include "scene/occluders.h"

namespace dlls {

class RadialSweep {
  public:
    // center: the canvas point c rays converge to; a > 0: the convergence per unit height;
    // relevant: [optional] the canvas rectangle the queried segments stay in.
    // buffers: [optional] storage to build the face tables in (taken; see release()).
    RadialSweep(const OccluderMask &mask, Point2 center, double a, const Rect *relevant = nullptr,
                SweepBuffers *buffers = nullptr);
    // Gives the tables' storage back for the next sweep (this sweep is then empty).
    void release(SweepBuffers &buffers);

    // True when the segment q(z), z in [z0, z1], from receiver point p meets the mask.
    bool hits(Point2 p, double z0, double z1) const {
        float v = 1;
        hitRow(p.x, 0, p.y, 1, z0, z1, 0.0f, &v);
        return v == 0;
    }

    // Row form of hits() for p_q = (x0 + q dx, y), q = 0..n-1, dx >= 0: multiplies v[q] by
    // `transmittance` where the segment hits. The row splits into at most three runs of one
    // face each (rx = x - c.x is monotone in q): on the y faces a segment's cells are the same
    // for the whole run and only the table row moves; on the x faces the row is minor / major.
    void hitRow(double x0, double dx, double y, int n, double z0, double z1, float transmittance,
                float *v) const;

    // Cells in the resampled tables (the build cost).
    size_t cells() const;

  private:
    // A face's table is a window of a lattice fixed by the whole mask and c alone (row g is
    // centred at s0 + g ds, column n at t0 + n dt), so a table built for part of the mask
    // (`relevant`) reads exactly what the whole table would: results do not depend on the
    // render window.
    struct Face {
        int rows = 0, cols = 0;
        int rowLo = 0, colLo = 0;  // lattice indices of table row 0 and column 0
        double s0 = 0, invDs = 0;
        double t0 = 0, invDt = 0;
        SweepTable prefix;
    };
    void buildFace(Face &face, bool xMajor, double sign, const Rect &box, const Rect &whole,
                   const OccluderMask &mask);

    Point2 center_;
    double a_ = 0;
    bool centerInside_ = false;
    std::array<Face, 4> faces_;  // +x, -x, +y, -y
};

}  // namespace dlls
