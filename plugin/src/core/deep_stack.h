// deep_stack.h: running a recursive library call on a stack of known size.
//
// librsvg renders by recursion (groups, filters, masks, <use>); the safety pass bounds the
// depth (svg/svg_safety.h), but what that depth needs depends on the stack it runs on, and a
// host's worker threads may have small ones (musl: 128 KiB; measured: a depth-128 document
// needs between 512 KiB and 1 MiB). So each render call runs on a thread with kDeepStackBytes
// of stack, while the caller waits: the same result, on any host thread. The threads are kept
// parked between calls (a scene of thousands of objects makes thousands of calls; starting a
// thread and mapping its stack each time cost more than drawing a small object).
#pragma once

#include <cstddef>
#include <functional>

namespace dlls {

inline constexpr size_t kDeepStackBytes = size_t(32) << 20;  // reserved, touched as used

// Runs work() to completion on a thread with kDeepStackBytes of stack; exceptions propagate
// to the caller. Throws Error(OutOfMemory) when no thread can be started. Called from such a
// thread, runs work() in place: a loop of many library calls moved onto a deep stack at once
// pays for one hand-over (about 20 us), not one per call.
void runOnDeepStack(const std::function<void()> &work);

}  // namespace dlls
