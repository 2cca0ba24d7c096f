#include "file_io.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace demo {

namespace {

// The bytes of the regular file open at fd, refused beyond maxBytes (by its size first, before a
// byte is read, and again if it grows while read).
std::vector<char> readOpenFile(int fd, const std::string &path, size_t maxBytes) {
    struct stat info {};
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
        throw std::runtime_error("cannot read " + path + ": no such file");
    if (uintmax_t(info.st_size) > maxBytes)
        throw std::runtime_error(path + " is " + std::to_string(info.st_size >> 20) +
                                 " MiB; the limit is " + std::to_string(maxBytes >> 20) + " MiB");
    std::vector<char> bytes;
    bytes.reserve(size_t(info.st_size));
    char chunk[65536];
    for (ssize_t n; (n = ::read(fd, chunk, sizeof chunk)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
        if (bytes.size() + size_t(n) > maxBytes)
            throw std::runtime_error("cannot read " + path + ": it grew while read");
        bytes.insert(bytes.end(), chunk, chunk + n);
    }
    return bytes;
}

}  // namespace

std::vector<char> readFile(const std::string &path, size_t maxBytes) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw std::runtime_error("cannot read " + path + ": " +
                                 (errno == ENOENT ? "no such file" : std::strerror(errno)));
    try {
        std::vector<char> bytes = readOpenFile(fd, path, maxBytes);
        ::close(fd);
        return bytes;
    } catch (...) {
        ::close(fd);
        throw;
    }
}

std::vector<char> readFileOrStdin(const std::string &path, size_t maxBytes) {
    if (path != "-") return readFile(path, maxBytes);
    std::vector<char> bytes;
    char chunk[65536];
    size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, stdin)) > 0) {
        if (bytes.size() + n > maxBytes)
            throw std::runtime_error("standard input is over the limit of " +
                                     std::to_string(maxBytes >> 10) + " KiB");
        bytes.insert(bytes.end(), chunk, chunk + n);
    }
    if (std::ferror(stdin)) throw std::runtime_error("cannot read standard input");
    return bytes;
}

void writeFileAtomically(const std::string &path, const std::vector<char> &bytes) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw std::runtime_error("cannot write " + path + ": no such folder " + folder.string());
    // Read-only: no write permission bit (even for root, who may write anyway), or no access.
    const fs::file_status status = fs::status(target, ec);
    if (fs::exists(status) &&
        ((status.permissions() & (fs::perms::owner_write | fs::perms::group_write |
                                  fs::perms::others_write)) == fs::perms::none ||
         ::access(path.c_str(), W_OK) != 0))
        throw std::runtime_error("cannot write " + path + ": it is read-only (not replaced)");
    // Created exclusively under a random name: a link planted beside the target is never
    // followed.
    std::string leaf(1, '.');  // (GCC 12 warns, wrongly, on "." + a string)
    leaf += target.filename().string();
    leaf += ".tmp-XXXXXX";
    std::string name = (folder / leaf).string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    // The target's mode when it exists, else a new file's under the umask (mkstemp gives 0600).
    if (fs::exists(status)) {
        ::fchmod(fd, mode_t(status.permissions()) & 07777);
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::fchmod(fd, 0666 & ~mask);
    }
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += size_t(n);
    }
    const bool ok = done == bytes.size() && ::fsync(fd) == 0;
    ::close(fd);
    if (ok) fs::rename(name, target, ec);
    if (!ok || ec) {
        std::remove(name.c_str());
        throw std::runtime_error("cannot write " + path + ": " +
                                 (ok ? ec.message() : std::string(std::strerror(errno))));
    }
}

std::string fileBehind(const std::string &path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(path, ec))) return path;
    const fs::path target = fs::canonical(path, ec);
    if (ec) throw std::runtime_error("cannot write " + path + ": a link to nothing");
    return target.string();
}

DocumentLock::DocumentLock(const std::string &path, size_t maxBytes) {
    // Lock the file, then check the path still names it: a writer that replaced it meanwhile
    // (a rename over the path) leaves us a lock on the old file, so take the new one's.
    for (int attempt = 0; attempt < 100; ++attempt) {
        fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd_ < 0) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
        while (::flock(fd_, LOCK_EX) != 0)
            if (errno != EINTR)
                throw std::runtime_error("cannot lock " + path + ": " + std::strerror(errno));
        struct stat held {
        }, named{};
        if (::fstat(fd_, &held) == 0 && ::stat(path.c_str(), &named) == 0 &&
            held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
            try {
                bytes_ = readOpenFile(fd_, path, maxBytes);
            } catch (...) {
                ::close(fd_);  // (a constructor that throws runs no destructor)
                throw;
            }
            return;
        }
        ::close(fd_);
        fd_ = -1;
    }
    throw std::runtime_error("cannot lock " + path + ": it keeps being replaced");
}

DocumentLock::~DocumentLock() {
    if (fd_ >= 0) ::close(fd_);  // (closing releases the lock)
}

}  // namespace demo
