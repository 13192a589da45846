#pragma once
// Plugin kind "scan-importer": reads a surface scan file into clean tooth meshes.
// Threading: import() may run on a worker thread, several at once; it must not touch shared state.

#include "opal/mesh/MeshCleanup.h"
#include "opal/plugin/PluginInterface.h"

#include <QtPlugin>

#include <filesystem>
#include <string>
#include <vector>

namespace opal {

struct ImportOptions {
    CleanupOptions cleanup;
};

struct ImportedScan {
    std::filesystem::path source;
    std::string format;  // "STL (binary)", "PLY (ascii)", ...
    CleanedScan scan;
    double read_ms = 0.0;     // parsing the file
    double cleanup_ms = 0.0;  // welding, repair, components, normals
};

class ScanImporter : public PluginInterface {
public:
    // Lower-case extensions without the dot: {"stl", "ply"}.
    std::vector<std::string> extensions() const { return doExtensions(); }
    bool canImport(const std::filesystem::path& file) const;

    // Checks that the file exists, is a regular, readable, non-empty file, then imports it.
    // Every error message starts with the file's name.
    Result<ImportedScan> import(const std::filesystem::path& file, const ImportOptions& options = {}) const;

private:
    virtual std::vector<std::string> doExtensions() const = 0;
    virtual Result<ImportedScan> doImport(const std::filesystem::path& file, const ImportOptions& options) const = 0;
};

}  // namespace opal

#define OPAL_SCAN_IMPORTER_IID "org.opal.ScanImporter/1"
Q_DECLARE_INTERFACE(opal::ScanImporter, OPAL_SCAN_IMPORTER_IID)
