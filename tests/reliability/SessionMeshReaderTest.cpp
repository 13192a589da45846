// The reader of a session's meshes (opal/io/ExactPly.h): exact, and strict.
#include "SampleMeshes.h"
#include "TestPaths.h"

#include "opal/io/ExactPly.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

using namespace opal;
using namespace opal::test;

// The reader of a session's meshes on what its fuzzer found (scripts/fuzz.sh): a count that
// threw when parsed, faces OpenMesh threw on. Each is an error that names the file.
TEST(SessionMeshReader, RefusesWhatItsFuzzerFoundByName) {
    std::size_t inputs = 0;
    for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "tests" / "reliability" / "session_mesh_regressions")) {
        ++inputs;
        const auto mesh = readExactPly(entry.path());
        ASSERT_FALSE(mesh) << entry.path();
        EXPECT_EQ(mesh.error().rfind(entry.path().string() + ": ", 0), 0u) << mesh.error();
    }
    EXPECT_GE(inputs, 4u);
}

TEST(SessionMeshReader, ReadsBackExactlyWhatItWrote) {
    ToothMesh mesh = sampleMolarMesh();
    mesh.update_normals();
    const auto file = scratchDir("exact-ply") / "enamel.ply";
    std::ofstream(file, std::ios::binary) << exactPlyBytes(mesh);
    auto back = readExactPly(file);
    ASSERT_TRUE(back) << back.error();
    ASSERT_EQ(back->n_vertices(), mesh.n_vertices());
    ASSERT_EQ(back->n_faces(), mesh.n_faces());
    for (const auto v : mesh.vertices()) {
        ASSERT_EQ(back->point(v), mesh.point(v));
        ASSERT_EQ(back->normal(v), mesh.normal(v));
    }
    // Another PLY layout is not a session's mesh, even a valid one.
    const std::string bytes = exactPlyBytes(mesh);
    std::string other = bytes;
    other.replace(other.find("property uchar alpha"), std::strlen("property uchar alpha"), "property uchar gamma");
    std::ofstream(file, std::ios::binary) << other;
    EXPECT_NE(readExactPly(file).error().find("its PLY layout is another one"), std::string::npos);
}
