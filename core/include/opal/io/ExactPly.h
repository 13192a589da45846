#pragma once
// The meshes of a session, written and read back exactly: binary little-endian PLY with one
// fixed layout (position, normal and RGBA colour per vertex; triangles), so that a reopened
// tooth has the very vertices, in the very order, that were saved (the dentine's correspondence
// to the enamel is by vertex index). The reader takes only this layout, checks every count
// against the file's size and every corner against the vertices, and names the file in its
// errors; any other PLY goes through the scan importer instead.

#include "opal/mesh/ToothMesh.h"
#include "opal/util/Result.h"

#include <filesystem>
#include <string>

namespace opal {

// The file's bytes, for writing (and for naming the file by its content).
std::string exactPlyBytes(const ToothMesh& mesh);
Result<ToothMesh> readExactPly(const std::filesystem::path& file);

}  // namespace opal
