// parallel.h: runs a body over the tiles of a pixel window on several threads.
//
// The calling thread works too and is the only one that reports progress, so the host's
// callback is always called on the thread that made the call. A cancel stops handing out
// tiles; an exception in any worker is rethrown on the caller.
#pragma once

#include <functional>

#include "core/pixel_grid.h"

namespace dlls {

// progress(fraction) returns true to cancel. Returns false when cancelled.
bool parallelTiles(const TileWindow &window, int tileSize, int threads,
                   const std::function<void(const TileWindow &)> &body,
                   const std::function<bool(double)> &progress);

int defaultThreadCount();

}  // namespace dlls
