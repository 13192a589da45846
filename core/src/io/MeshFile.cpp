#include "opal/io/MeshFile.h"

#include "opal/io/FileChecks.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <unistd.h>

namespace opal {

Status writeMesh(const std::filesystem::path& file, const ToothMesh& mesh) {
    const std::string name = displayName(file);
    const std::string extension = lowerExtension(file);
    if (extension != "ply" && extension != "stl" && extension != "obj")
        return makeError(name + ": unknown mesh format '" + extension + "' (use .ply, .stl or .obj)");
    std::filesystem::path temporary = file;
    temporary += ".tmp-" + std::to_string(::getpid()) + "." + extension;
    OpenMesh::IO::Options options;
    if (extension != "obj") options += OpenMesh::IO::Options::Binary;
    std::error_code ignored;
    if (!OpenMesh::IO::write_mesh(mesh, temporary.string(), options)) {
        std::filesystem::remove(temporary, ignored);
        return makeError(name + ": cannot write the mesh (is the folder writable?)");
    }
    return replaceWithTemporary(temporary, file);
}

}  // namespace opal
