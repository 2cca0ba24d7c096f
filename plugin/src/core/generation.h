// generation.h: process-unique identities for values that caches key on. An address names an
// object only while it lives: a freed scene's, set's or gel's address is soon another's, so a
// cache keyed by it would hand one object's results to the next (an accumulator showing a
// destroyed scene's shadows). A generation is never reused.
#pragma once

#include <atomic>
#include <cstdint>

namespace dlls {

// 1, 2, 3, ... (0 is never returned: it stands for "none").
inline uint64_t nextGeneration() {
    static std::atomic<uint64_t> last{0};
    return last.fetch_add(1, std::memory_order_relaxed) + 1;
}

}  // namespace dlls
