// temporary_path.h: where a file is written before it is renamed into place, so the target
// is never partial or clobbered: a hidden name beside it, unique per process and per call.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace dlls::abi {

inline std::filesystem::path temporaryPathBeside(const std::filesystem::path &target,
                                                 const std::string &extension) {
    static std::atomic<uint64_t> serial{0};
    return target.parent_path() /
           ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" +
            std::to_string(serial++) + extension);
}

}  // namespace dlls::abi
