// relief.h: the top of a profiled raised object as a height field h(x) over its outline
// (scene/height_profile.h). A plane is exact (h = base + max(0, t + g u.(x - c))); a bevel or a
// dome keeps heights at the centres of a grid of cells, from the Euclidean distance of each
// cell centre to the outline (an exact distance transform of the inside cells), read
// bilinearly. Its normal is n = normalize(-grad h, 1); docs/design.md, "Relief".
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/geometry.h"
#include "scene/height_profile.h"

namespace dlls {

class Relief {
  public:
    // The height field of `profile` for an object of `height` over `elevation` whose shape
    // `inside` tells (sampled at cell centres of a grid over `bounds` at `scale` cells per
    // canvas unit; unused by a plane), a plane rising from its value at `bounds`' centre.
    Relief(const HeightProfile &profile, double elevation, double height, const Rect &bounds,
           double scale, const std::function<bool(Point2)> &inside);

    // The top over canvas point p (p inside the outline; the field fades to the elevation
    // within a cell outside it).
    double heightAt(Point2 p) const;
    // The gradient of heightAt at p (canvas units of height per canvas unit).
    Vector2 gradientAt(Point2 p) const;
    // The horizontal spacing below which the field has no detail (the grid's cell, which a
    // ray's march steps by; for a plane, a thousandth of the bounds: its rays are exact).
    double cellSize() const { return cell_; }
    double bottom() const { return elevation_; }
    // An upper bound of heightAt over the 8 x 8 cells about p (a march skips a ray's samples
    // above it without reading the field). Not for a plane (its rays are solved).
    double boundNear(Point2 p) const {
        const double x = (p.x - bounds_.x) * scale_, y = (p.y - bounds_.y) * scale_;
        if (!(x >= 0 && y >= 0 && x < width_ && y < rows_)) return elevation_;
        return blockMax_[size_t(int(y) / kBlock) * blocksX_ + size_t(int(x) / kBlock)];
    }
    // A plane's top over p is base + max(0, planeAt(p)), planeAt linear (plane() only).
    bool plane() const { return profile_.kind == ProfileKind::Plane; }
    double planeAt(Point2 p) const {
        const Vector2 d = p - centre_;
        return height_ + rise_.x * d.x + rise_.y * d.y;
    }
    size_t bytes() const { return heights_.capacity() * sizeof(float); }

  private:
    double gridHeight(double x, double y) const;  // bilinear, x and y in cell units
    HeightProfile profile_;
    double elevation_, height_;
    Rect bounds_;
    Point2 centre_;
    Vector2 rise_;  // a plane's gradient
    double scale_ = 1, cell_ = 1;
    int width_ = 0, rows_ = 0;
    std::vector<float> heights_;  // row-major cell centres, absolute heights
    static constexpr int kBlock = 8;
    int blocksX_ = 0;
    std::vector<float> blockMax_;  // per block, the most of its cells and their neighbours
};

// The exact Euclidean distance, in cells, from each cell centre of a width x rows grid to the
// nearest centre of a cell outside (inside[k] == 0); 0 outside. Cells beyond the grid count as
// outside. Felzenszwalb and Huttenlocher's two passes of lower envelopes of parabolas.
std::vector<float> distanceToOutside(const std::vector<unsigned char> &inside, int width, int rows);

}  // namespace dlls
