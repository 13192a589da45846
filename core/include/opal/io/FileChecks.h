#pragma once
// The checks every file reader makes before it opens a file, with messages that name the file.

#include "opal/util/Result.h"

#include <filesystem>
#include <string>

namespace opal {

// "molar.stl" as the user typed it, for messages.
std::string displayName(const std::filesystem::path& file);

// Exists, is a regular file (not a directory), can be opened for reading, is not empty.
// Returns the size in bytes.
Result<std::uintmax_t> checkReadableFile(const std::filesystem::path& file);

std::string lowerExtension(const std::filesystem::path& file);  // "stl", no dot

// The last step of an atomic save: renames the finished `temporary` over `file`, or removes it
// and says why (naming `file`).
Status replaceWithTemporary(const std::filesystem::path& temporary, const std::filesystem::path& file);

}  // namespace opal
