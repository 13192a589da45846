// libFuzzer target: the reader of a session's meshes (opal/io/ExactPly.h), which takes only the
// layout Opal writes and must refuse anything else by name.
#include "opal/io/ExactPly.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("opal-fuzz-session-mesh-" + std::to_string(::getpid()) + ".ply");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    const auto mesh = opal::readExactPly(file);
    if (!mesh && mesh.error().rfind(file.string() + ": ", 0) != 0) std::abort();
    if (mesh && mesh->n_faces() > size) std::abort();
    return 0;
}
