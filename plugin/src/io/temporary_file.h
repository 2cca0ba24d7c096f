// temporary_file.h: where a file is written before it is renamed over its target, so the
// target is never partial or clobbered.
//
// The temporary is created exclusively (mkstemps: O_CREAT | O_EXCL, a random name) in the
// target's folder, so no link planted under a guessable name is ever followed. A target that
// exists but may not be written (read-only) is refused rather than silently replaced.
#pragma once

#include <filesystem>
#include <string>

namespace dlls {

// Creates an empty temporary file beside target (same folder, hidden name, ending in
// extension) and returns its path. Throws Error(Io) naming the target: no such folder, a
// read-only target, or no temporary could be created.
std::filesystem::path createTemporaryBeside(const std::filesystem::path &target,
                                            const std::string &extension);

}  // namespace dlls
