// libFuzzer target: one scan format through the real importer plugin (header checks, OpenMesh's
// reader, the clean-up). Built once per format with OPAL_FUZZ_EXTENSION ("stl", "ply", ...),
// since the importer chooses its reader by the file's extension.
#include "opal/plugin/PluginRegistry.h"
#include "opal/plugin/ScanImporter.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

const opal::ScanImporter* importer() {
    static opal::PluginRegistry plugins;
    static const opal::ScanImporter* found = [] {
        plugins.loadFile(OPAL_FUZZ_IMPORTER_PLUGIN);
        for (const opal::ScanImporter* candidate : plugins.scanImporters()) return candidate;
        std::abort();  // a build problem, not a finding
    }();
    return found;
}

// The importer reads files; a file in memory-backed /dev/shm keeps each run cheap.
const std::filesystem::path& scratchFile() {
    static const std::filesystem::path file = [] {
        const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
        return dir / ("opal-fuzz-" + std::to_string(::getpid()) + "." OPAL_FUZZ_EXTENSION);
    }();
    return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    {
        std::ofstream out(scratchFile(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    const auto scan = importer()->import(scratchFile());
    // An error must name the file; a result must hold clean teeth.
    if (!scan && scan.error().rfind(scratchFile().string() + ": ", 0) != 0) std::abort();
    if (scan)
        for (const auto& tooth : scan->scan.components)
            if (tooth.n_faces() == 0) std::abort();
    return 0;
}
