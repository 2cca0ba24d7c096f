#include "io/temporary_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace dlls {

namespace {

// The process's umask, read without setting it (umask(2) would race the host's other threads
// creating files); 022 when the kernel does not say.
mode_t currentUmask() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
    return 022;
}

}  // namespace

std::filesystem::path createTemporaryBeside(const std::filesystem::path &target,
                                            const std::string &extension) {
    namespace fs = std::filesystem;
    const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw Error(ErrorCode::Io,
                    "cannot write " + target.string() + ": no such folder " + folder.string());
    // Read-only: no write permission bit (even for root, who may write anyway), or no access.
    const fs::file_status status = fs::status(target, ec);
    if (fs::exists(status) &&
        ((status.permissions() & (fs::perms::owner_write | fs::perms::group_write |
                                  fs::perms::others_write)) == fs::perms::none ||
         ::access(target.c_str(), W_OK) != 0))
        throw Error(ErrorCode::Io,
                    "cannot write " + target.string() + ": it is read-only (not replaced)");
    std::string hidden = ".";  // (appended, not "." + s: GCC 12 warns falsely on that)
    hidden += target.filename().string();
    hidden += ".tmp-XXXXXX";
    hidden += extension;
    const std::string pattern = (folder / hidden).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemps(name.data(), int(extension.size()));
    if (fd < 0)
        throw Error(ErrorCode::Io, "cannot write " + target.string() + ": " + std::strerror(errno));
    // mkstemps creates 0600; the file renamed over the target gets the target's mode, or a new
    // file's (0666 less the umask), as any program writing it in place would give.
    struct stat existing {};
    const mode_t mode = ::stat(target.c_str(), &existing) == 0 ? existing.st_mode & 07777
                                                               : 0666 & ~currentUmask();
    ::fchmod(fd, mode);
    ::close(fd);
    return fs::path(name.data());
}

}  // namespace dlls
