// edge_cells.h: a shape's outline inside a mask cell, recovered from anti-aliased coverage.
//
// A cell the outline crosses is split into kSubcells x kSubcells sub-cells; each holds the
// half-plane {n . x <= d} (sub-cell coordinates in [0, 1]^2) whose area in the sub-cell is the
// coverage Cairo rasterized there, with its normal from the coverage gradient around it
// (isotropic Sobel). A straight edge is recovered exactly up to the gradient's angle error
// (a fraction of a degree: a few thousandths of a sub-cell), a curve up to its sagitta over a
// sub-cell. Where one half-plane does not explain the coverage around a sub-cell (a corner:
// it would cut the corner off by up to a third of a sub-cell), the sub-cell is the
// intersection or union of two lines carried over from clean sub-cells along the two edges,
// whichever reproduces the 3 x 3 coverage around it best. Segment tests against these shapes
// are exact: each half-plane test is linear along a segment.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace dlls {

inline constexpr int kSubcells = 4;  // sub-cells per cell side

struct HalfPlane {
    float nx = 0, ny = 0, d = -1;  // inside: nx x + ny y <= d; (0, 0, +-1): full, empty
    bool contains(double x, double y) const { return nx * x + ny * y <= d; }
};
inline constexpr HalfPlane kFullSubcell{0, 0, 1}, kEmptySubcell{0, 0, -1};

// One sub-cell's inside: a, a and b, or a or b.
struct SubcellShape {
    enum Mode : uint8_t { kOne = 0, kBoth = 1, kEither = 2 };
    HalfPlane a, b;
    Mode mode = kOne;
    bool contains(double x, double y) const {
        switch (mode) {
            case kBoth:
                return a.contains(x, y) && b.contains(x, y);
            case kEither:
                return a.contains(x, y) || b.contains(x, y);
            default:
                return a.contains(x, y);
        }
    }
};

using EdgeCell = std::array<SubcellShape, kSubcells * kSubcells>;  // row-major sub-cells

// The half-plane of a sub-cell with coverage `alpha` in (0, 1) whose coverage grows along
// (gx, gy) (need not be unit; zero: the nearer of full and empty).
HalfPlane halfPlaneFromCoverage(double alpha, double gx, double gy);

// Coverage as 8-bit alpha, row-major with `stride` bytes per row; (x, y) outside
// [0, width) x [0, height) reads as empty. fit() gives sub-cell (x, y)'s half-plane.
struct CoverageRaster {
    const uint8_t *data;
    int width, height, stride;
    double at(int x, int y) const {
        if (x < 0 || y < 0 || x >= width || y >= height) return 0;
        return data[size_t(y) * stride + x] * (1.0 / 255);
    }
    SubcellShape fit(int x, int y) const;

  private:
    HalfPlane line(int x, int y) const;  // the single half-plane of sub-cell (x, y)
    // Squared coverage error of `shape` (in sub-cell (x, y)'s coordinates) over the 3 x 3
    // sub-cells around (x, y).
    double residual(const SubcellShape &shape, int x, int y) const;
};

// The area of `shape` inside the unit square at (dx, dy) of its sub-cell's coordinates.
double areaInSquare(const SubcellShape &shape, double dx, double dy);

// A segment a + t d, t in [0, 1], in mask cell units, with the reciprocals of d (+-inf where
// a component is 0): the walk's own parameter, so a cell's piece needs no division.
struct CellRay {
    double ax, ay, dx, dy, invDx, invDy;
};

struct EdgeCellView;  // scene/packed_edge_cells.h: a stored EdgeCell

// True when the piece t in [ta, tb] of `ray`, inside cell (i, j), meets the inside of `cell`.
bool segmentMeetsEdgeCell(const EdgeCellView &cell, const CellRay &ray, int i, int j, double ta,
                          double tb);

}  // namespace dlls
