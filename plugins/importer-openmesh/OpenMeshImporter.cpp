#include "OpenMeshImporter.h"

#include "HeaderCheck.h"
#include "SoupSink.h"
#include "opal/io/FileChecks.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <chrono>

namespace opal::importer {

Status OpenMeshImporter::doInitialise(const PluginContext&) {
    // OpenMesh's readers write their complaints ("cannot open material file") to global
    // streams shared by all threads; the importer reports errors itself.
    omlog().disable();
    omout().disable();
    omerr().disable();
    return Status::success();
}

std::vector<std::string> OpenMeshImporter::doExtensions() const { return {"stl", "ply", "obj", "off"}; }

Result<ImportedScan> OpenMeshImporter::doImport(const std::filesystem::path& file, const ImportOptions& options) const {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto size = checkReadableFile(file);
    if (!size) return makeError(size.error());
    auto format = checkHeader(file, *size);
    if (!format) return makeError(format.error());

    TriangleSoup soup;
    SoupSink sink(soup);
    OpenMesh::IO::Options requested = OpenMesh::IO::Options::VertexColor | OpenMesh::IO::Options::FaceColor |
                                      OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::ColorAlpha;
    // OpenMesh picks its reader by extension; the header check has already confirmed the format.
    if (!OpenMesh::IO::IOManager().read(file.string(), sink, requested))
        return makeError("OpenMesh could not read it as " + format->name + " (malformed content)");
    const auto read_end = Clock::now();
    if (soup.triangles.empty())
        return makeError("no faces could be read from it as " + format->name +
                         (soup.positions.empty() ? " (no vertices either: is it really this format?)" : ""));

    auto cleaned = cleanScan(soup, options.cleanup);
    if (!cleaned) return makeError(cleaned.error());
    ImportedScan scan;
    scan.source = file;
    scan.format = format->name;
    scan.scan = std::move(cleaned).value();
    scan.read_ms = std::chrono::duration<double, std::milli>(read_end - start).count();
    scan.cleanup_ms = std::chrono::duration<double, std::milli>(Clock::now() - read_end).count();
    return scan;
}

}  // namespace opal::importer
