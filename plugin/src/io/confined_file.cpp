#include "io/confined_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "core/ascii.h"
#include "core/error.h"

namespace dlls {
namespace {

struct FdCloser {
    int fd;
    ~FdCloser() {
        if (fd >= 0) ::close(fd);
    }
};

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// The path a reference names: "file:" URLs lose their scheme and host, percent escapes are
// decoded; any other scheme is refused.
std::string pathOfReference(const std::string &reference, const std::string &what) {
    std::string r = reference;
    const size_t colon = r.find(':');
    const size_t slash = r.find('/');
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash)) {
        const std::string scheme = asciiLower(r.substr(0, colon));
        if (scheme != "file")
            throw Error(
                ErrorCode::Unsupported,
                what + " '" + reference + "': only files are read (no " + scheme + ": URLs)");
        r = r.substr(colon + 1);
        if (r.rfind("//", 0) == 0) {
            const size_t end = r.find('/', 2);
            if (end != 2 && r.compare(2, end - 2, "localhost") != 0)
                throw Error(ErrorCode::Unsupported,
                            what + " '" + reference + "': files on other hosts are not read");
            r = end == std::string::npos ? "" : r.substr(end);
        }
    }
    std::string out;
    for (size_t i = 0; i < r.size(); ++i) {
        if (r[i] == '%' && i + 2 < r.size() && hexValue(r[i + 1]) >= 0 && hexValue(r[i + 2]) >= 0) {
            out += char(hexValue(r[i + 1]) * 16 + hexValue(r[i + 2]));
            i += 2;
        } else {
            out += r[i];
        }
    }
    if (out.find('\0') != std::string::npos)
        throw Error(ErrorCode::Io, what + " '" + reference + "': the path holds a NUL byte");
    return out;
}

std::string realPath(const std::string &path) {
    std::unique_ptr<char, decltype(&std::free)> resolved(::realpath(path.c_str(), nullptr),
                                                         &std::free);
    return resolved ? std::string(resolved.get()) : std::string();
}

bool inside(const std::string &path, const std::string &root) {
    if (root.empty()) return false;
    if (root == "/") return true;
    return path.size() > root.size() && path.compare(0, root.size(), root) == 0 &&
           path[root.size()] == '/';
}

std::vector<uint8_t> readOpen(int fd, const std::string &path, size_t maxBytes,
                              const std::string &what) {
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
        throw Error(ErrorCode::Io, "cannot read " + what + " " + path + ": not a regular file");
    if (uint64_t(st.st_size) > maxBytes)
        throw Error(ErrorCode::Limit, what + " " + path + " is " + std::to_string(st.st_size) +
                                          " bytes; the limit is " + std::to_string(maxBytes));
    std::vector<uint8_t> bytes(size_t(st.st_size));
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += size_t(n);
    }
    // A file that grew or shrank while read is refused rather than half-read.
    uint8_t extra = 0;
    if (done != bytes.size() || ::read(fd, &extra, 1) != 0)
        throw Error(ErrorCode::Io, "cannot read " + what + " " + path + ": it changed while read");
    return bytes;
}

}  // namespace

ConfinedFile readConfined(const std::string &reference, const Confinement &confinement,
                          size_t maxBytes, const std::string &what) {
    const std::string named = pathOfReference(reference, what);
    if (named.empty()) throw Error(ErrorCode::Io, what + ": an empty file reference");
    const bool absolute = named[0] == '/';
    if (!absolute && confinement.baseDir.empty())
        throw Error(ErrorCode::Io, what + " '" + reference +
                                       "': a relative reference needs the document's folder");
    const std::string joined = absolute ? named : confinement.baseDir + "/" + named;
    const std::string resolved = realPath(joined);
    if (resolved.empty())
        throw Error(ErrorCode::Io,
                    "cannot read " + what + " '" + reference + "': " + std::strerror(errno));
    bool allowed = inside(resolved, realPath(confinement.baseDir));
    for (const std::string &root : confinement.extraRoots)
        allowed = allowed || inside(resolved, realPath(root));
    if (!allowed)
        throw Error(ErrorCode::Io,
                    what + " '" + reference + "' resolves to " + resolved +
                        ", outside the document's folder" +
                        (confinement.extraRoots.empty() ? "" : " and the allowed folders") +
                        ": not read");
    const int fd = ::open(resolved.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        throw Error(ErrorCode::Io,
                    "cannot read " + what + " " + resolved + ": " + std::strerror(errno));
    FdCloser closer{fd};
    return {resolved, readOpen(fd, resolved, maxBytes, what)};
}

std::vector<uint8_t> readBounded(const std::string &path, size_t maxBytes,
                                 const std::string &what) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        throw Error(ErrorCode::Io, "cannot read " + what + " " + path + ": " +
                                       (errno == ENOENT ? "no such file" : std::strerror(errno)));
    FdCloser closer{fd};
    return readOpen(fd, path, maxBytes, what);
}

}  // namespace dlls
