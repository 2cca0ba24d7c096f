#include "metrics.h"

#include <algorithm>
#include <cmath>

namespace bench {

std::vector<Region> classifyRegions(const std::vector<float> &reference,
                                    const std::vector<float> &unshadowed, int width, int margin) {
    std::vector<Region> regions(reference.size() / 3);
    for (size_t p = 0; p < regions.size(); ++p) {
        float e = 0, u = 0;
        for (int c = 0; c < 3; ++c) {
            e += reference[p * 3 + c];
            u += unshadowed[p * 3 + c];
        }
        if (u <= 1e-6f) {
            regions[p] = Region::Dark;  // outside the light
        } else {
            const float v = e / u;
            regions[p] = v > 0.9999f ? Region::Lit : v < 1e-4f ? Region::Umbra : Region::Penumbra;
        }
    }
    // "Fully" lit or umbra: the whole neighbourhood is; pixels next to an edge count as
    // penumbra (a pixel-accurate edge is the penumbra's business).
    const int height = int(regions.size()) / width;
    std::vector<Region> out = regions;
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            Region &r = out[size_t(j) * width + i];
            if (r != Region::Lit && r != Region::Umbra) continue;
            for (int dj = -margin; dj <= margin && r != Region::Penumbra; ++dj)
                for (int di = -margin; di <= margin; ++di) {
                    const int x = i + di, y = j + dj;
                    if (x < 0 || y < 0 || x >= width || y >= height) continue;
                    const Region n = regions[size_t(y) * width + x];
                    if (n != Region::Dark && n != regions[size_t(j) * width + i]) {
                        r = Region::Penumbra;
                        break;
                    }
                }
        }
    return out;
}

namespace {

double percentile99(std::vector<float> &v) {
    if (v.empty()) return 0;
    const size_t k = std::min(v.size() - 1, size_t(0.99 * double(v.size())));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
}

}  // namespace

ErrorStats compare(const std::vector<float> &image, const std::vector<float> &reference,
                   const std::vector<Region> &regions) {
    ErrorStats s;
    double err = 0, ref = 0, penErr = 0, penRef = 0;
    std::vector<float> perPixel(regions.size()), lit, umbra;
    for (size_t p = 0; p < regions.size(); ++p) {
        float worst = 0;
        for (int c = 0; c < 3; ++c) {
            const double d = double(image[p * 3 + c]) - reference[p * 3 + c];
            const double r = reference[p * 3 + c];
            err += d * d;
            ref += r * r;
            if (regions[p] == Region::Penumbra) {
                penErr += d * d;
                penRef += r * r;
            }
            worst = std::max(worst, float(std::abs(d)));
        }
        perPixel[p] = worst;
        if (regions[p] == Region::Lit) lit.push_back(worst);
        if (regions[p] == Region::Umbra) umbra.push_back(worst);
    }
    s.p99Lit = percentile99(lit);
    s.p99Umbra = percentile99(umbra);
    s.relRmse = ref > 0 ? std::sqrt(err / ref) : 0;
    s.penumbraRelRmse = penRef > 0 ? std::sqrt(penErr / penRef) : 0;
    s.p99 = percentile99(perPixel);
    return s;
}

}  // namespace bench
