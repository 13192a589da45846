// libFuzzer target: the session loader (`.opal` JSON). The session's meshes are real ones, a
// saved session's (OPAL_FUZZ_SESSION_MESHES names their folder; scripts/fuzz.sh makes it), so
// that the fuzzed JSON reaches every part of the loader: teeth, meshes, material, effects,
// camera, environment. An error must name the session file.
#include "opal/app/Session.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {
std::filesystem::path session;
opal::PluginRegistry* plugins = nullptr;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const char* meshes = std::getenv("OPAL_FUZZ_SESSION_MESHES");
    if (!meshes) {
        std::fprintf(stderr, "opal-fuzz-session: set OPAL_FUZZ_SESSION_MESHES to a saved session's mesh folder\n");
        std::abort();
    }
    const auto dir = std::filesystem::temp_directory_path() / ("opal-fuzz-session-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    session = dir / "seed.opal";
    std::filesystem::copy(meshes, opal::sessionMeshFolder(session),
                          std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
    plugins = new opal::PluginRegistry;
    plugins->loadFile(OPAL_FUZZ_ENVIRONMENT_PLUGIN);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    {
        std::ofstream out(session, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    const auto opened = opal::openSession(session, *plugins);
    if (!opened && opened.error().rfind(session.string(), 0) != 0 &&
        opened.error().find(opal::sessionMeshFolder(session).string()) == std::string::npos)
        std::abort();
    return 0;
}
