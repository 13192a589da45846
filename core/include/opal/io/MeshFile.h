#pragma once
// Writing meshes: an edited crown, an exported dentine.

#include "opal/mesh/ToothMesh.h"
#include "opal/util/Result.h"

#include <filesystem>

namespace opal {

// The format follows the extension: .ply and .stl binary, .obj text. Written to a temporary
// file beside the target and renamed over it, so a failed or interrupted write never damages
// the file that was there.
Status writeMesh(const std::filesystem::path& file, const ToothMesh& mesh);

}  // namespace opal
