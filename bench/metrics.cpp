#include "metrics.h"

#include <algorithm>
#include <cmath>

namespace bench {

std::vector<Region> classifyRegions(const std::vector<float> &reference,
                                    const std::vector<float> &unshadowed) {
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
    return regions;
}

ErrorStats compare(const std::vector<float> &image, const std::vector<float> &reference,
                   const std::vector<Region> &regions) {
    ErrorStats s;
    double err = 0, ref = 0, penErr = 0, penRef = 0;
    std::vector<float> perPixel(regions.size());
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
        if (regions[p] == Region::Lit) s.maxLit = std::max(s.maxLit, double(worst));
        if (regions[p] == Region::Umbra) s.maxUmbra = std::max(s.maxUmbra, double(worst));
    }
    s.relRmse = ref > 0 ? std::sqrt(err / ref) : 0;
    s.penumbraRelRmse = penRef > 0 ? std::sqrt(penErr / penRef) : 0;
    if (!perPixel.empty()) {
        const size_t k = std::min(perPixel.size() - 1, size_t(0.99 * double(perPixel.size())));
        std::nth_element(perPixel.begin(), perPixel.begin() + k, perPixel.end());
        s.p99 = perPixel[k];
    }
    return s;
}

}  // namespace bench
