#pragma once

#include "opal/plugin/ScanImporter.h"

#include <QObject>

namespace opal::importer {

// STL (binary and ASCII), PLY (ASCII and binary, with per-vertex and per-face colours), OBJ
// (a missing .mtl is ignored) and OFF, parsed by OpenMesh's readers.
class OpenMeshImporter final : public QObject, public ScanImporter {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_SCAN_IMPORTER_IID FILE "plugin.json")
    Q_INTERFACES(opal::ScanImporter)

private:
    Status doInitialise(const PluginContext& context) override;
    std::vector<std::string> doExtensions() const override;
    Result<ImportedScan> doImport(const std::filesystem::path& file, const ImportOptions& options) const override;
};

}  // namespace opal::importer
