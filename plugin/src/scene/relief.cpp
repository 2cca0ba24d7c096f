#include "scene/relief.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dlls {

namespace {

// Squared distances along one line: out[q] = min over p of (q - p)^2 + f[p] (f infinite
// where nothing is), by the lower envelope of the parabolas rooted at the p.
void envelope1d(const double *f, int n, double *out, std::vector<int> &v, std::vector<double> &z) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v.resize(size_t(n));
    z.resize(size_t(n) + 1);
    int k = -1;
    auto meet = [&](int q, int p) {  // where the parabolas of q and p cross
        return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
    };
    for (int q = 0; q < n; ++q) {
        if (f[q] == inf) continue;
        if (k < 0) {
            k = 0;
            v[0] = q;
            z[0] = -inf;
            z[1] = inf;
            continue;
        }
        double s = meet(q, v[size_t(k)]);
        while (s <= z[size_t(k)]) s = meet(q, v[size_t(--k)]);  // (z[0] = -inf ends it)
        ++k;
        v[size_t(k)] = q;
        z[size_t(k)] = s;
        z[size_t(k) + 1] = inf;
    }
    if (k < 0) {
        std::fill(out, out + n, inf);
        return;
    }
    int j = 0;
    for (int q = 0; q < n; ++q) {
        while (z[size_t(j) + 1] < q) ++j;
        const double d = q - v[size_t(j)];
        out[q] = d * d + f[v[size_t(j)]];
    }
}

// Three passes of a 3 x 3 box over the inside cells (about a Gaussian of one cell): the
// distance to the nearest cell centre outside turns by whole cells' directions, which the
// normals would show as facets radiating from the middle.
void smoothInside(std::vector<float> &d, const std::vector<unsigned char> &inside, int width,
                  int rows) {
    std::vector<float> next(d.size());
    for (int pass = 0; pass < 3; ++pass) {
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < width; ++i) {
                const size_t k = size_t(j) * width + i;
                if (!inside[k]) {
                    next[k] = 0;
                    continue;
                }
                double sum = 0;
                int n = 0;
                for (int b = std::max(0, j - 1); b <= std::min(rows - 1, j + 1); ++b)
                    for (int a = std::max(0, i - 1); a <= std::min(width - 1, i + 1); ++a) {
                        const size_t m = size_t(b) * width + a;
                        // (Outside neighbours count at the outline: half a cell away.)
                        sum += inside[m] ? d[m] : 0.5f;
                        ++n;
                    }
                next[k] = float(sum / n);
            }
        d.swap(next);
    }
}

}  // namespace

std::vector<float> distanceToOutside(const std::vector<unsigned char> &inside, int width,
                                     int rows) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    // A margin of one outside cell all round: cells beyond the grid are outside.
    const int w = width + 2, h = rows + 2;
    std::vector<double> grid(size_t(w) * h, 0.0);
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < width; ++i)
            grid[size_t(j + 1) * w + size_t(i + 1)] = inside[size_t(j) * width + i] ? inf : 0.0;
    std::vector<int> v;
    std::vector<double> z, line(size_t(std::max(w, h))), out(size_t(std::max(w, h)));
    for (int i = 0; i < w; ++i) {  // columns
        for (int j = 0; j < h; ++j) line[size_t(j)] = grid[size_t(j) * w + i];
        envelope1d(line.data(), h, out.data(), v, z);
        for (int j = 0; j < h; ++j) grid[size_t(j) * w + i] = out[size_t(j)];
    }
    for (int j = 0; j < h; ++j) {  // rows
        envelope1d(&grid[size_t(j) * w], w, out.data(), v, z);
        std::copy(out.begin(), out.begin() + w, grid.begin() + ptrdiff_t(j) * w);
    }
    std::vector<float> distance(size_t(width) * rows);
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < width; ++i)
            distance[size_t(j) * width + i] =
                float(std::sqrt(grid[size_t(j + 1) * w + size_t(i + 1)]));
    return distance;
}

Relief::Relief(const HeightProfile &profile, double elevation, double height, const Rect &bounds,
               double scale, const std::function<bool(Point2)> &inside)
    : profile_(profile),
      elevation_(elevation),
      height_(height),
      bounds_(bounds),
      centre_(bounds.center()) {
    if (profile.kind == ProfileKind::Plane) {
        const Vector2 u = profile.riseDirection();
        rise_ = u * profile.slope;
        cell_ = std::max(bounds.width, bounds.height) / 1000;
        return;
    }
    scale_ = scale;
    cell_ = 1 / scale;
    width_ = std::max(1, int(std::ceil(bounds.width * scale)));
    rows_ = std::max(1, int(std::ceil(bounds.height * scale)));
    std::vector<unsigned char> in(size_t(width_) * rows_);
    for (int j = 0; j < rows_; ++j)
        for (int i = 0; i < width_; ++i)
            in[size_t(j) * width_ + i] =
                inside({bounds.x + (i + 0.5) / scale, bounds.y + (j + 0.5) / scale});
    std::vector<float> cells = distanceToOutside(in, width_, rows_);
    smoothInside(cells, in, width_, rows_);
    // The outline lies about halfway between an inside centre and the nearest outside one.
    double widest = 0;
    for (const float d : cells) widest = std::max(widest, double(d));
    const double w =
        profile.kind == ProfileKind::Dome ? std::max(0.0, widest - 0.5) / scale : profile.width;
    heights_.resize(cells.size());
    for (size_t k = 0; k < cells.size(); ++k) {
        const double d = cells[k] > 0 ? std::max(0.0, cells[k] - 0.5) / scale : 0.0;
        heights_[k] = float(cells[k] > 0 ? elevation + height * profileFraction(profile.kind, d, w)
                                         : elevation);
    }
    // (Bilinear values between centres read the neighbours: a block's bound counts them.)
    blocksX_ = (width_ + kBlock - 1) / kBlock;
    const int blocksY = (rows_ + kBlock - 1) / kBlock;
    blockMax_.assign(size_t(blocksX_) * blocksY, float(elevation));
    for (int j = 0; j < rows_; ++j)
        for (int i = 0; i < width_; ++i) {
            const float h = heights_[size_t(j) * width_ + i];
            for (int b = std::max(0, j - 1) / kBlock; b <= std::min(rows_ - 1, j + 1) / kBlock; ++b)
                for (int a = std::max(0, i - 1) / kBlock; a <= std::min(width_ - 1, i + 1) / kBlock;
                     ++a) {
                    float &m = blockMax_[size_t(b) * blocksX_ + a];
                    m = std::max(m, h);
                }
        }
}

double Relief::gridHeight(double x, double y) const {
    // Cell centres at half-integers; beyond the grid the elevation.
    const double u = x - 0.5, v = y - 0.5;
    const int i = int(std::floor(u)), j = int(std::floor(v));
    const double fu = u - i, fv = v - j;
    auto at = [&](int a, int b) {
        if (a < 0 || b < 0 || a >= width_ || b >= rows_) return elevation_;
        return double(heights_[size_t(b) * width_ + a]);
    };
    const double top = at(i, j) + (at(i + 1, j) - at(i, j)) * fu;
    const double bottom = at(i, j + 1) + (at(i + 1, j + 1) - at(i, j + 1)) * fu;
    return top + (bottom - top) * fv;
}

double Relief::heightAt(Point2 p) const {
    if (profile_.kind == ProfileKind::Plane) {
        const Vector2 d = p - centre_;
        return elevation_ + std::max(0.0, height_ + rise_.x * d.x + rise_.y * d.y);
    }
    if (!(std::isfinite(p.x) && std::isfinite(p.y))) return elevation_;
    return gridHeight((p.x - bounds_.x) * scale_, (p.y - bounds_.y) * scale_);
}

Vector2 Relief::gradientAt(Point2 p) const {
    if (profile_.kind == ProfileKind::Plane) {
        const Vector2 d = p - centre_;
        return height_ + rise_.x * d.x + rise_.y * d.y > 0 ? rise_ : Vector2{0, 0};
    }
    // Central differences over one cell: the bilinear field's mean slope there.
    const double x = (p.x - bounds_.x) * scale_, y = (p.y - bounds_.y) * scale_;
    if (!(std::isfinite(x) && std::isfinite(y))) return {0, 0};
    const double gx = (gridHeight(x + 0.5, y) - gridHeight(x - 0.5, y)) * scale_;
    const double gy = (gridHeight(x, y + 0.5) - gridHeight(x, y - 0.5)) * scale_;
    return {gx, gy};
}

}  // namespace dlls
