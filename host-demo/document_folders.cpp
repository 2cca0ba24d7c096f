#include "document_folders.h"

#include <filesystem>
#include <stdexcept>

namespace demo {

namespace fs = std::filesystem;

void DocumentFolders::addTo(CLI::App &command) {
    command
        .add_option("--base-dir", baseDir,
                    "the folder the document's images and stored gel resolve in (default: the "
                    "scene's; a host working on a temporary copy passes the original's)")
        ->group("Files");
    command
        .add_option("--allow-dir", allowed,
                    "a further folder the document's files may come from (repeatable)")
        ->group("Files");
}

std::string DocumentFolders::base(const std::string &scene) const {
    auto folder = [](const std::string &dir, const char *option) {
        std::error_code error;
        if (!fs::is_directory(dir, error))
            throw std::invalid_argument(std::string(option) + " " + dir + " is not a folder");
        return fs::absolute(dir).lexically_normal().string();
    };
    for (const std::string &dir : allowed) folder(dir, "--allow-dir");
    return baseDir.empty() ? fs::absolute(scene).parent_path().string()
                           : folder(baseDir, "--base-dir");
}

}  // namespace demo
