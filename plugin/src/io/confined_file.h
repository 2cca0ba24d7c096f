// confined_file.h: reading a file that a document names, and only inside the folders it may
// name (after every symlink is resolved), bounded in size before a byte is read.
//
// A document is hostile: its references may be absolute, climb out with "..", be URLs, or
// point at links planted to lead elsewhere. The rule is simple: a reference resolves against
// the document's folder; the resolved real path must lie inside that folder or one of the
// extra roots the host allows; then the file is opened without following a final symlink and
// must be a regular file no larger than the caller's cap.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dlls {

struct Confinement {
    std::string baseDir;                  // relative references resolve here; empty: none do
    std::vector<std::string> extraRoots;  // further folders a reference may resolve into
};

struct ConfinedFile {
    std::string path;            // the resolved real path
    std::vector<uint8_t> bytes;  // its contents
};

// A reference as a document writes it (a relative or absolute path, or a file: URL, percent
// escapes decoded) resolved and read. Throws Error(Io | Limit | Unsupported) naming `what`.
ConfinedFile readConfined(const std::string &reference, const Confinement &confinement,
                          size_t maxBytes, const std::string &what);

// Reads a file the host named (no confinement), bounded by maxBytes before reading.
std::vector<uint8_t> readBounded(const std::string &path, size_t maxBytes, const std::string &what);

}  // namespace dlls
