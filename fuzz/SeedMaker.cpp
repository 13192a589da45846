// Makes the fuzzers' seeds from real scans: a patch of each scan's first tooth (its first faces,
// a few hundred triangles: small enough for the fuzzer to mutate quickly, real enough to reach
// every branch of the readers) written in every format and encoding the importer reads.
//   opal-fuzz-seeds OUT_DIR SCAN...   ->  OUT_DIR/{stl,ply,obj,off}/<scan>_<encoding>.<ext>
// and a session of the first scan's patch: OUT_DIR/session/seed.opal with its meshes, and those
// meshes again in OUT_DIR/session-mesh/.
#include "opal/app/Session.h"
#include "opal/io/ExactPly.h"
#include "opal/layers/DentineScaling.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/plugin/ScanImporter.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <filesystem>
#include <iostream>

namespace {
constexpr std::size_t patch_faces = 300;

opal::ToothMesh patchOf(const opal::ToothMesh& tooth) {
    opal::ToothMesh patch;
    std::vector<opal::ToothMesh::VertexHandle> copied(tooth.n_vertices());
    for (const auto face : tooth.faces()) {
        if (patch.n_faces() >= patch_faces) break;
        std::vector<opal::ToothMesh::VertexHandle> corners;
        for (const auto vertex : tooth.fv_range(face)) {
            auto& handle = copied[vertex.idx()];
            if (!handle.is_valid()) handle = patch.add_vertex(tooth.point(vertex));
            corners.push_back(handle);
        }
        patch.add_face(corners);
    }
    return patch;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::cerr << "usage: opal-fuzz-seeds OUT_DIR SCAN...\n";
        return 2;
    }
    opal::PluginRegistry plugins;
    plugins.loadFile(OPAL_FUZZ_IMPORTER_PLUGIN);
    const std::filesystem::path out = argv[1];
    using Options = OpenMesh::IO::Options;
    const struct {
        const char* extension;
        const char* encoding;
        Options::Flag flags;
    } formats[] = {{"stl", "binary", Options::Binary}, {"stl", "ascii", Options::Default},
                   {"ply", "binary", Options::Binary}, {"ply", "ascii", Options::Default},
                   {"obj", "ascii", Options::Default}, {"off", "ascii", Options::Default}};
    int written = 0;
    bool session_written = false;
    for (int i = 2; i < argc; ++i) {
        const std::filesystem::path scan = argv[i];
        auto importer = plugins.importerFor(scan);
        if (!importer) continue;
        auto imported = (*importer)->import(scan);
        if (!imported || imported->scan.components.empty()) {
            std::cerr << "opal-fuzz-seeds: skipped " << scan << ": " << (imported ? "no teeth" : imported.error()) << "\n";
            continue;
        }
        const opal::ToothMesh patch = patchOf(imported->scan.components.front());
        if (!session_written) {
            opal::Scene scene;
            opal::Tooth tooth("seed", std::make_shared<const opal::ToothMesh>(patch), opal::ToothType::Molar, opal::Jaw::Lower);
            scene.teeth.push_back(tooth);
            scene.effects.setUnchecked("stains.severity", {0.5});
            std::filesystem::create_directories(out / "session");
            const auto session = out / "session" / "seed.opal";
            if (opal::saveSession(session, scene)) {
                std::filesystem::create_directories(out / "session-mesh");
                for (const auto& mesh : std::filesystem::directory_iterator(opal::sessionMeshFolder(session)))
                    std::filesystem::copy_file(mesh.path(), out / "session-mesh" / mesh.path().filename(),
                                               std::filesystem::copy_options::overwrite_existing);
                session_written = true;
            }
        }
        for (const auto& format : formats) {
            const auto dir = out / format.extension;
            std::filesystem::create_directories(dir);
            const auto file = dir / (scan.stem().string() + "_" + format.encoding + "." + format.extension);
            if (OpenMesh::IO::write_mesh(patch, file.string(), Options(format.flags))) ++written;
        }
    }
    std::cout << "opal-fuzz-seeds: " << written << " seeds in " << out << "\n";
    return written > 0 ? 0 : 1;
}
