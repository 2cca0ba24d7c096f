// file_io.h: whole-file reads and atomic writes (a temporary beside the target, renamed over
// it), so a failed save never leaves a partial or clobbered document.
#pragma once

#include <string>
#include <vector>

namespace demo {

// Throws std::runtime_error naming the file.
std::vector<char> readFile(const std::string &path);
void writeFileAtomically(const std::string &path, const std::vector<char> &bytes);

}  // namespace demo
