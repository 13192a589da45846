#include "opal/app/SceneLoading.h"

#include "opal/mesh/LabelRegions.h"

#include "opal/io/MeshFile.h"
#include "opal/plugin/DentineBuilder.h"
#include "opal/plugin/EnvironmentLoader.h"
#include "opal/util/Paths.h"

#include <cctype>
#include <optional>

namespace opal {

Result<std::vector<ImportSummary>> importScans(const PluginRegistry& plugins,
                                               const std::vector<std::filesystem::path>& files,
                                               std::vector<Tooth>& teeth, const ImportOptions& options) {
    std::vector<Tooth> imported;
    std::vector<ImportSummary> summaries;
    for (const auto& file : files) {
        auto importer = plugins.importerFor(file);
        if (!importer) return makeError(importer.error());
        auto scan = (*importer)->import(file, options);
        if (!scan) return makeError(scan.error());
        ImportSummary summary{file, scan->format, 0, 0, scan->read_ms, scan->cleanup_ms, scan->scan.report};
        const std::string stem = file.stem().string();
        const ToothType type = guessToothType(file.filename().string());
        const Jaw jaw = guessJaw(file.filename().string());
        auto& components = scan->scan.components;
        for (std::size_t i = 0; i < components.size(); ++i) {
            const std::string name = components.size() == 1 ? stem : stem + " #" + std::to_string(i + 1);
            auto mesh = std::make_shared<const ToothMesh>(std::move(components[i]));
            imported.emplace_back(name, std::move(mesh), type, jaw);
            imported.back().setColourFlags(scan->scan.has_vertex_colours, scan->scan.has_face_colours);
            summary.triangles += imported.back().triangleCount();
            ++summary.teeth;
        }
        summaries.push_back(summary);
    }
    for (auto& tooth : imported) teeth.push_back(std::move(tooth));
    return summaries;
}

Result<std::vector<std::filesystem::path>> exportDentine(const std::vector<Tooth>& teeth, const std::filesystem::path& folder) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) return makeError(folder.string() + ": cannot create the folder: " + error.message());
    std::vector<std::filesystem::path> written;
    for (const Tooth& tooth : teeth) {
        if (!tooth.hasDentine()) continue;
        // Tooth names come from file names and may carry characters a file name should not.
        std::string name = tooth.name();
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
        const std::filesystem::path file = folder / (name + "_dentine.ply");
        if (const Status status = writeMesh(file, *tooth.dentineShared()); !status) return makeError(status.error());
        written.push_back(file);
    }
    return written;
}

Status buildDentine(const PluginRegistry& plugins, std::vector<Tooth>& teeth, const std::string& method) {
    const DentineBuilder* builder = nullptr;
    std::string available;
    for (const DentineBuilder* candidate : plugins.dentineBuilders()) {
        if (candidate->method() == method) builder = candidate;
        available += (available.empty() ? "" : ", ") + candidate->method();
    }
    if (!builder)
        return makeError("no dentine builder for the method \"" + method + "\"" +
                         (available.empty() ? std::string(" (no dentine-builder plugin is loaded)") : " (available: " + available + ")"));
    std::vector<std::shared_ptr<const ToothMesh>> built;
    for (const Tooth& tooth : teeth) {
        if (!tooth.isTooth()) {  // gingiva, a cast base: no layers
            built.push_back(nullptr);
            continue;
        }
        auto dentine = builder->build(tooth, tooth.enamelThickness());
        if (!dentine) return makeError(tooth.name() + ": " + dentine.error());
        built.push_back(std::make_shared<const ToothMesh>(std::move(dentine).value()));
    }
    // A builder that keeps the enamel's vertex count keeps its vertices in order (the scaling);
    // one that remeshes gives a surface of its own.
    for (std::size_t i = 0; i < teeth.size(); ++i)
        teeth[i].setDentine(built[i], built[i] && built[i]->n_vertices() == teeth[i].enamel().n_vertices()
                                          ? Tooth::DentineCorrespondence::VertexForVertex
                                          : Tooth::DentineCorrespondence::Separate);
    return Status::success();
}

Result<std::vector<Tooth>> splitByLabels(const Tooth& surface) {
    // Labels on the faces, or else on the vertices.
    std::size_t colours = distinctFaceColours(surface.enamel(), 64);
    std::optional<ToothMesh> from_vertices;
    if (colours < 2 && surface.hasVertexColours() && distinctVertexColours(surface.enamel(), 64) >= 2) {
        from_vertices = withFaceLabelsFromVertices(surface.enamel());
        colours = distinctFaceColours(*from_vertices, 64);
    }
    if (colours < 2) return makeError(surface.name() + ": its faces and vertices carry no labels (one colour)");
    if (colours > 64) return makeError(surface.name() + ": more than 64 colours, a colour scan rather than labels");
    std::vector<LabelRegion> regions = splitByFaceColour(from_vertices ? *from_vertices : surface.enamel());
    std::vector<std::size_t> tooth_faces;
    for (std::size_t i = 1; i < regions.size(); ++i) tooth_faces.push_back(regions[i].mesh.n_faces());
    std::sort(tooth_faces.begin(), tooth_faces.end());
    const std::size_t median = tooth_faces.empty() ? 0 : tooth_faces[tooth_faces.size() / 2];
    std::vector<Tooth> parts;
    int tooth_number = 0, other_number = 0;
    for (std::size_t i = 0; i < regions.size(); ++i) {
        const bool gingiva = i == 0 || regions[i].mesh.n_faces() * 20 < median;
        const std::string name = surface.name() + (gingiva ? (i == 0 ? " gingiva" : " gingiva #" + std::to_string(++other_number))
                                                           : " tooth " + std::to_string(++tooth_number));
        Tooth part(name, std::make_shared<const ToothMesh>(std::move(regions[i].mesh)), surface.type(), surface.jaw());
        part.setColourFlags(surface.hasVertexColours(), true);
        part.setDentineMethod(surface.dentineMethod());
        part.setEnamelThickness(surface.enamelThickness());
        if (gingiva) part.setRole(SurfaceRole::Gingiva);
        parts.push_back(std::move(part));
    }
    return parts;
}

Status buildEachToothsDentine(const PluginRegistry& plugins, std::vector<Tooth>& teeth) {
    for (Tooth& tooth : teeth) {
        std::vector<Tooth> one = {tooth};
        if (const Status built = buildDentine(plugins, one, tooth.dentineMethod()); !built) return built;
        tooth = std::move(one.front());
    }
    return Status::success();
}

Status loadDentineMesh(const PluginRegistry& plugins, const std::filesystem::path& file, Tooth& tooth) {
    auto importer = plugins.importerFor(file);
    if (!importer) return makeError(importer.error());
    auto scan = (*importer)->import(file);
    if (!scan) return makeError(scan.error());
    // Components come largest first.
    tooth.setDentine(std::make_shared<const ToothMesh>(std::move(scan->scan.components.front())),
                     Tooth::DentineCorrespondence::Separate);
    return Status::success();
}

Result<Environment> loadEnvironment(const PluginRegistry& plugins, const std::filesystem::path& file) {
    auto loader = plugins.environmentLoaderFor(file);
    if (!loader) return makeError(loader.error());
    auto image = (*loader)->load(file);
    if (!image) return makeError(image.error());
    Environment environment;
    environment.source = file.string();
    environment.image = std::make_shared<const EnvironmentImage>(std::move(image).value());
    return environment;
}

std::filesystem::path bundledSampleScan() { return dataDirectory() / "samples" / "molar_lower_with_roots.ply"; }
std::filesystem::path bundledEnvironment() { return dataDirectory() / "envmaps" / "studio.exr"; }

}  // namespace opal
