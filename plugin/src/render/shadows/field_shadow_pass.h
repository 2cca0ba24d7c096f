// field_shadow_pass.h: one hard-shadow pass of parallel rays over a whole region, walked along
// the light's lines through an occluder field (render/shadows/occluder_field.h).
//
// The rays of a pass all have the slope sigma (canvas units per unit height). Lines of that
// slope through the field's cells are digital lines: along the major axis a (the one sigma moves
// along more), line k holds cell (a, k + floor(1/2 + rho (a + 1/2))), rho = sigma_b / sigma_a:
// the sheared lattice of the per-object sweeps, over all objects at once. A receiver at field
// coordinates (A, B) lies on line floor(B - rho A) (within half a cell of its true ray), at
// position A. A ray from it at height z is at A + z D along the line (D = sigma_a in cells per
// unit height); it meets an occluder sample (cell centre a + 1/2, heights [bottom, top]) when
// that centre lies in the run z in [bottom, top] (a run shorter than a cell: when the centre
// is the one nearest its middle), as the per-object sweeps tested it. So each occluder sample
// hides one interval of the receivers on its line, and one walk of the line toward the light
// shades all of them: opaque samples by a count, partial ones by a sum of their quantized
// -log transmittance (each object once per ray: a later sample of the same object extends its
// interval, never doubles it). Integer sums make every receiver's value independent of where
// the region starts or how lines are split among threads.
//
// Rays converging on a point c (a lamp's emitter point, at finite height) are walked the same
// way along digital lines through c: in each of the four faces around c (where x - c.x or
// y - c.y dominates) a line holds the cells at one ratio u = minor / major (lines 1/T apart, T
// the face's farthest receiver: within half a cell of each other there), and a ray at height z
// from a receiver at distance t (along the major axis) is at t (1 - z a): a sample's centre at
// t_c hides the receivers t in [t_c / (1 - bottom a), t_c / (1 - top a)], walked from c out.
//
// Cost: the region's receivers plus the field's cells between them and the light (up to the
// tallest top's reach), whatever the number of objects.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "core/parallel.h"
#include "render/shadows/occluder_field.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {

// A pass's rays: slope(p) = slope - convergence p (canvas units per unit height); parallel when
// convergence is 0, else converging on the canvas point slope / convergence (a lamp's emitter
// point overhead).
struct PassRays {
    Vector2 slope;
    double convergence = 0;
    double ox = 0.5, oy = 0.5;  // the receivers' sample point in each pixel
};

// The grid an occluder field of `set` is sampled on for passes over `grid`: the masks' own
// cells (so the field holds their cells exactly), unless those are more than twice finer than
// the receivers' pixels.
PixelGrid fieldGridFor(const OccluderSet &set, const PixelGrid &grid);

// The cells of `fieldGrid` a field needs for `passes` over `region` (pixels of `grid`): the
// region swept toward the light to the tallest top, within the occluders' bounds (empty when
// none reach).
TileWindow fieldBoxFor(const OccluderSet &set, const PixelGrid &fieldGrid, const PixelGrid &grid,
                       const TileWindow &region, const std::vector<PassRays> &passes);

// A pass's receiver coordinates (reused pass after pass).
struct FieldPassBuffers {
    std::vector<double> major, minor;
    std::vector<int32_t> shift;
    // Converging rays: each receiver's face, line and distance, and the receivers by line.
    std::vector<uint8_t> face;
    std::vector<int32_t> line;
    std::vector<double> distance, ratio;
    std::vector<uint32_t> order, lineStart;
};

// v[(j - region.y0) * width + (i - region.x0)] = the transmittance along the pass's ray from
// each receiver of `region` (pixels of `grid`). `field` covers fieldBoxFor(...) for the pass's
// slope (cells beyond it cast nothing).
void fieldShadowPass(const OccluderField &field, const PixelGrid &fieldGrid, const OccluderSet &set,
                     const PixelGrid &grid, const TileWindow &region, const PassRays &rays,
                     int threads, FieldPassBuffers &buffers, float *v);
// The converging case of fieldShadowPass (render/shadows/radial_field_pass.cpp), called with v set
// to 1 and a non-empty region and field.
void radialFieldPass(const OccluderField &field, const PixelGrid &fieldGrid, const OccluderSet &set,
                     const PixelGrid &grid, const TileWindow &region, const PassRays &rays,
                     int threads, FieldPassBuffers &buffers, float *v);

}  // namespace dlls
