#pragma once
// Where the tests find their files. The build passes the directories in as definitions.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace opal::test {

inline std::filesystem::path sourceDir() { return OPAL_TEST_SOURCE_DIR; }
inline std::filesystem::path buildDir() { return OPAL_TEST_BUILD_DIR; }
inline std::filesystem::path samplesDir() { return sourceDir() / "resources" / "samples"; }
inline std::filesystem::path sampleMolar() { return samplesDir() / "molar_lower_with_roots.ply"; }
inline std::filesystem::path sampleIncisor() { return samplesDir() / "incisor_upper_central_lowpoly.obj"; }
inline std::filesystem::path pluginDir() { return buildDir() / "lib" / "opal" / "plugins"; }
inline std::filesystem::path testPluginDir() { return buildDir() / "tests" / "plugins"; }
// ../shared/data/scans beside the repository, read-only; absent on some machines.
inline std::filesystem::path sharedScansDir() { return sourceDir().parent_path() / "shared" / "data" / "scans"; }

// A fresh, empty directory for one test.
inline std::filesystem::path scratchDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("opal-test-" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace opal::test

#define OPAL_SKIP_WITHOUT_SHARED_SCANS()                                                              \
    do {                                                                                              \
        if (!std::filesystem::is_directory(::opal::test::sharedScansDir()))                           \
            GTEST_SKIP() << "the shared scans are not here: " << ::opal::test::sharedScansDir();      \
    } while (0)
