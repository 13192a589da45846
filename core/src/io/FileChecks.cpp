#include "opal/io/FileChecks.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#ifndef _WIN32
#include <fcntl.h>
#include <unistd.h>
#endif

namespace opal {

std::string displayName(const std::filesystem::path& file) { return file.string(); }

Result<std::uintmax_t> checkReadableFile(const std::filesystem::path& file) {
    const std::string name = displayName(file);
    std::error_code error;
    const auto status = std::filesystem::status(file, error);
    if (error || !std::filesystem::exists(status)) return makeError(name + ": no such file");
    if (std::filesystem::is_directory(status)) return makeError(name + ": is a directory, not a file");
    if (!std::filesystem::is_regular_file(status)) return makeError(name + ": is not a regular file");
    std::ifstream probe(file, std::ios::binary);
    if (!probe) return makeError(name + ": cannot be opened for reading (permission denied?)");
    const auto size = std::filesystem::file_size(file, error);
    if (error) return makeError(name + ": cannot read its size: " + error.message());
    if (size == 0) return makeError(name + ": the file is empty");
    return size;
}

std::string lowerExtension(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    if (!extension.empty() && extension.front() == '.') extension.erase(0, 1);
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

namespace {
// The bytes on the disk, not only in the page cache: after a power cut the renamed file must be
// the whole new one. (A killed process loses nothing the kernel has; a machine that stops can.)
bool flushToDisk(const std::filesystem::path& path, bool directory) {
#ifdef _WIN32
    (void)path;
    (void)directory;
    return true;  // MoveFileEx replaces the file; NTFS journals the rename
#else
    const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0) return false;
    const bool flushed = ::fsync(fd) == 0;
    ::close(fd);
    return flushed;
#endif
}
}  // namespace

Status replaceWithTemporary(const std::filesystem::path& temporary, const std::filesystem::path& file) {
    if (!flushToDisk(temporary, false)) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        return makeError(displayName(file) + ": cannot write the file to the disk (is it full?)");
    }
    std::error_code rename_error;
    std::filesystem::rename(temporary, file, rename_error);
    if (rename_error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        return makeError(displayName(file) + ": cannot replace the file: " + rename_error.message());
    }
    // The rename itself lives in the folder's entry.
    flushToDisk(file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path(), true);
    return Status::success();
}

}  // namespace opal
