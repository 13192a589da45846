#pragma once
// The bundled samples as meshes, read straight through OpenMesh (no importer plugin, no clean-up):
// for the tests of what reads and writes meshes.

#include "TestPaths.h"

#include "opal/mesh/ToothMesh.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <gtest/gtest.h>

namespace opal::test {

inline ToothMesh sampleMolarMesh() {
    ToothMesh mesh;
    EXPECT_TRUE(OpenMesh::IO::read_mesh(mesh, sampleMolar().string())) << sampleMolar();
    return mesh;
}

}  // namespace opal::test
