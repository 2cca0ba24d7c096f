// unshadowed_image.h: the unshadowed irradiance E0 = I_c N [Gbar F0 + g . M] over the light's
// footprint (render/unshadowed/gel_filter.h, geometry_field.h).
//
// Rows are composed on demand, and materialised once the same gel filter, geometry field and
// intensity are asked for again: a drag (a new light every frame) composes each row once,
// straight into the output, while progressive passes over one light copy stored rows. A coarse
// filter (a wide blur) is composed on its own grid first and interpolated, so a row costs
// three interpolated channels per pixel instead of nine planes and the geometry terms.
#pragma once

#include <cstdint>
#include <vector>

#include "core/parallel.h"
#include "render/base/footprint.h"
#include "render/unshadowed/coarse_taps.h"
#include "render/unshadowed/gel_filter.h"
#include "render/unshadowed/geometry_field.h"

namespace dlls {

class UnshadowedImage {
  public:
    // Starts over for this filter and geometry (both must outlive the use of this object).
    void prepare(const FilteredGel &gel, const GeometryField &geometry, float scale, int threads);
    // Stores every row (later rows are copies).
    void materialise(int threads);
    bool materialised() const { return stored_; }

    const TileWindow &window() const { return window_; }
    // Writes row j (absolute) of the window, RGB, to out.
    void row(int j, float *out) const;

  private:
    void composeRow(int j, float *out) const;
    const FilteredGel *gel_ = nullptr;
    const GeometryField *geometry_ = nullptr;
    float scale_ = 1;
    TileWindow window_{0, 0, 0, 0};
    // Coarse filters: E0 at the plane cells, and each output column's taps.
    std::vector<float> cells_;
    CoarseTaps taps_;
    bool stored_ = false;
    std::vector<float> rgb_;
};

}  // namespace dlls
