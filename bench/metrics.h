// metrics.h: error of an irradiance image against a converged reference, overall and per
// region (lit, umbra, penumbra; from the reference's ratio to its unshadowed twin).
#pragma once

#include <cstdint>
#include <vector>

namespace bench {

enum class Region : uint8_t { Lit, Umbra, Penumbra, Dark };

// Per pixel, from the reference E and the unshadowed reference U rendered with the same
// samples: the ratio E/U is then exactly the sampled visibility.
std::vector<Region> classifyRegions(const std::vector<float> &reference,
                                    const std::vector<float> &unshadowed);

struct ErrorStats {
    double relRmse = 0;          // sqrt(sum (E - R)^2 / sum R^2), RGB
    double p99 = 0;              // 99th percentile of |E - R| over pixels (max over RGB)
    double maxLit = 0, maxUmbra = 0;
    double penumbraRelRmse = 0;  // relRmse restricted to penumbra pixels
};

ErrorStats compare(const std::vector<float> &image, const std::vector<float> &reference,
                   const std::vector<Region> &regions);

}  // namespace bench
