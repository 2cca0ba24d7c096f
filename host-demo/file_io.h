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

// The file a write to path replaces: a symbolic link's final target (so the link stays a link
// to the updated file), else path itself. A dangling link is refused.
std::string fileBehind(const std::string &path);

// A document edited in place: an advisory lock (flock) held from its read to its replacement,
// so concurrent editors take turns instead of losing all but one update. A writer that was
// waiting while another replaced the file reads the replacement.
class DocumentLock {
  public:
    // Blocks until the lock on path's current file is held; reads it (refused beyond maxBytes).
    explicit DocumentLock(const std::string &path, size_t maxBytes = 64u << 20);
    ~DocumentLock();
    DocumentLock(const DocumentLock &) = delete;
    DocumentLock &operator=(const DocumentLock &) = delete;
    const std::vector<char> &bytes() const { return bytes_; }

  private:
    int fd_ = -1;
    std::vector<char> bytes_;
};

}  // namespace demo
