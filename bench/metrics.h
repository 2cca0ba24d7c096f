// metrics.h: error of an irradiance image against a converged reference, overall and per
// region (lit, umbra, penumbra; from the reference's ratio to its unshadowed twin).
#pragma once

#include <cstdint>
#include <vector>

namespace bench {

enum class Region : uint8_t { Lit, Umbra, Penumbra, Dark };

// Per pixel, from the reference E and the unshadowed reference U rendered with the same
// samples: the ratio E/U is then exactly the sampled visibility. Lit and umbra pixels within
// `margin` pixels of another region count as penumbra.
std::vector<Region> classifyRegions(const std::vector<float> &reference,
                                    const std::vector<float> &unshadowed, int width,
                                    int margin = 2);

struct ErrorStats {
    double relRmse = 0;               // sqrt(sum (E - R)^2 / sum R^2), RGB
    double p99 = 0;                   // 99th percentile of |E - R| over pixels (max over RGB)
    double p99Lit = 0, p99Umbra = 0;  // 99th percentile |E - R| in fully lit / umbra pixels
    double penumbraRelRmse = 0;       // relRmse restricted to penumbra pixels
};

ErrorStats compare(const std::vector<float> &image, const std::vector<float> &reference,
                   const std::vector<Region> &regions);

}  // namespace bench
