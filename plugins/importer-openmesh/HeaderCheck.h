#pragma once
// Checks a scan file's own description of itself (format signature, element counts) against its
// size before any reader sees it, so that a truncated file or a header that claims four billion
// triangles is an error message rather than a crash or a huge allocation.

#include "opal/util/Result.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace opal::importer {

struct FileFormat {
    std::string name;         // "STL (binary)", "PLY (ascii)", ...
    std::string extension;    // what OpenMesh's reader is chosen by
};

// Messages do not name the file; ScanImporter::import() puts its name in front.
Result<FileFormat> checkHeader(const std::filesystem::path& file, std::uintmax_t size);

}  // namespace opal::importer
