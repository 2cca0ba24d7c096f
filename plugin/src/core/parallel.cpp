#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace dlls {

int defaultThreadCount() {
    return std::max(1u, std::thread::hardware_concurrency());
}

bool parallelTiles(const TileWindow &window, int tileSize, int threads,
                   const std::function<void(const TileWindow &)> &body,
                   const std::function<bool(double)> &progress) {
    const int tilesX = (window.x1 - window.x0 + tileSize - 1) / tileSize;
    const int tilesY = (window.y1 - window.y0 + tileSize - 1) / tileSize;
    const int count = std::max(0, tilesX) * std::max(0, tilesY);
    if (count == 0) return true;
    std::atomic<int> next{0}, done{0};
    std::atomic<bool> stop{false}, cancelled{false};
    std::exception_ptr failure;
    std::mutex failureMutex;

    auto work = [&](bool reports) {
        while (!stop.load(std::memory_order_relaxed)) {
            const int t = next.fetch_add(1);
            if (t >= count) break;
            const int tx = t % tilesX, ty = t / tilesX;
            const TileWindow tile{window.x0 + tx * tileSize, window.y0 + ty * tileSize,
                                  std::min(window.x1, window.x0 + (tx + 1) * tileSize),
                                  std::min(window.y1, window.y0 + (ty + 1) * tileSize)};
            try {
                body(tile);
            } catch (...) {
                std::lock_guard lock(failureMutex);
                if (!failure) failure = std::current_exception();
                stop = true;
            }
            const int finished = done.fetch_add(1) + 1;
            if (reports && progress && progress(double(finished) / count)) cancelled = stop = true;
        }
    };

    const int workers = std::clamp(threads, 1, count) - 1;
    std::vector<std::thread> pool;
    pool.reserve(workers);
    for (int w = 0; w < workers; ++w) pool.emplace_back(work, false);
    work(true);
    for (auto &t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    // A cancel is a cancel even when other threads finished the remaining tiles meanwhile,
    // and so is a non-zero answer to the last report.
    if (cancelled) return false;
    return !(progress && progress(1.0));
}

}  // namespace dlls
