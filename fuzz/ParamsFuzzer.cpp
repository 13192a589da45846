// libFuzzer target: the material parameter files of `opal-render --params` (JSON). A file that
// is refused must leave the settings exactly as they were.
#include "opal/scene/MaterialParameters.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("opal-fuzz-params-" + std::to_string(::getpid()) + ".json");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    opal::MaterialSettings settings;
    const opal::Material before = settings.material;
    const opal::Status status = settings.applyJsonFile(file);
    if (!status) {
        if (status.error().rfind(file.string(), 0) != 0) std::abort();
        if (!(settings.material == before) || settings.t_min_mm || settings.t_max_mm) std::abort();
    }
    return 0;
}
