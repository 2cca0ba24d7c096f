// file_io.h: whole-file reads and atomic writes (a temporary beside the target, renamed over
// it), so a failed save never leaves a partial or clobbered document.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace demo {

// Throws std::runtime_error naming the file; files above maxBytes are refused unread.
std::vector<char> readFile(const std::string &path, size_t maxBytes = 64u << 20);
// readFile, or standard input when path is "-" (refused beyond maxBytes too).
std::vector<char> readFileOrStdin(const std::string &path, size_t maxBytes);
// A temporary created exclusively beside path, renamed over it; a read-only path is refused.
void writeFileAtomically(const std::string &path, const std::vector<char> &bytes);

}  // namespace demo
