#pragma once
// Building a scene from files through the plugins: what `opal` and `opal-render` both do.
// A failure leaves the scene that was passed in untouched.

#include "opal/plugin/PluginRegistry.h"
#include "opal/plugin/ScanImporter.h"
#include "opal/scene/Scene.h"
#include "opal/scene/ScanSize.h"

#include <filesystem>
#include <string>
#include <vector>

namespace opal {

struct ImportSummary {
    std::filesystem::path file;
    std::string format;
    std::size_t teeth = 0;
    std::size_t triangles = 0;
    double read_ms = 0.0;
    double cleanup_ms = 0.0;
    CleanupReport cleanup;
    ScanSize size;        // of what was imported, after `scale`: problem() says what is wrong
    double scale = 1.0;   // applied to the file's coordinates
    // For a file of one tooth: its type and jaw, and what they came from ("incisor, upper jaw,
    // from its shape: ends in a blade 6.7 mm wide, 2.1 mm thick; ...").
    std::string kind;
};

// Imports every file; each connected component becomes a tooth. A file of one tooth gets the
// type and jaw its shape shows (ToothShape.h; where the shape cannot tell a canine from a
// premolar, or the jaw, the file name decides if it names them); the parts of an arch, the
// type and jaw the file name names. Every coordinate is multiplied by `scale` (a file in another unit
// than millimetres), and each file's size is checked (summary.size). Either all files import and
// `teeth` gets them, or nothing changes.
Result<std::vector<ImportSummary>> importScans(const PluginRegistry& plugins,
                                               const std::vector<std::filesystem::path>& files,
                                               std::vector<Tooth>& teeth, const ImportOptions& options = {},
                                               double scale = 1.0);

// Builds every tooth's dentine with the dentine-builder plugin of the given method (the paper's
// "scaling", or the default "robust"). On failure no tooth is changed.
Status buildDentine(const PluginRegistry& plugins, std::vector<Tooth>& teeth, const std::string& method = "robust");
// A merged scan whose faces carry label colours (opal/mesh/LabelRegions.h), as one surface per
// label: the largest region is taken for the gingiva, the others for teeth; slivers (under a
// twentieth of the median tooth region's faces) become gingiva too, so that no part of the scan
// is lost and no sliver gets a dentine. Error when the surface has fewer than two label colours,
// or so many that they are a colour scan rather than labels (over 64).
Result<std::vector<Tooth>> splitByLabels(const Tooth& surface);

// The same, each tooth by its own method (Tooth::dentineMethod()).
Status buildEachToothsDentine(const PluginRegistry& plugins, std::vector<Tooth>& teeth);

// Writes each tooth's dentine as `folder`/NAME_dentine.ply, creating the folder; returns the
// files written.
// Both layers are closed as the renderer closes them, but for a hole whose cap would pass
// through the surface (CapCrossings.h): it stays open, and `notes` says so.
Result<std::vector<std::filesystem::path>> exportDentine(const std::vector<Tooth>& teeth, const std::filesystem::path& folder,
                                                         std::vector<std::string>* notes = nullptr);

// Gives the tooth a dentine read from a file (for instance segmented from a CT scan, section
// 1.1), in the same coordinates as the enamel. The file's largest connected part is used.
Status loadDentineMesh(const PluginRegistry& plugins, const std::filesystem::path& file, Tooth& tooth);

// Loads an environment map and computes its irradiance.
Result<Environment> loadEnvironment(const PluginRegistry& plugins, const std::filesystem::path& file);

// The bundled sample scan and environment, under dataDirectory().
std::filesystem::path bundledSampleScan();
std::filesystem::path bundledEnvironment();

}  // namespace opal
