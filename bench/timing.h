// timing.h: medians of wall-clock times (shared, noisy machines: never a single run).
#pragma once

#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

namespace bench {

// The median of values (taken by value: reordered).
inline double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
    return values[values.size() / 2];
}

template <class F>
double medianMilliseconds(int runs, F &&f) {
    std::vector<double> ms;
    for (int r = 0; r < std::max(1, runs); ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    return median(std::move(ms));
}

}  // namespace bench
