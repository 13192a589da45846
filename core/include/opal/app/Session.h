#pragma once
// A session: what a technician comes back to the next day. `crown.opal` is JSON (the teeth,
// the material, the effects' settings, the camera, the environment) with a format version; the
// meshes lie beside it in `crown.opal-meshes/` as binary PLY, each named by its content, so that
// an unchanged mesh is not written again. Saving is atomic for the whole session: the meshes are
// written first under new names, then the JSON replaces the old one in one rename, and only then
// are meshes that nothing refers to removed. A save killed at any moment leaves the previous
// session whole.
//
// Opening gives back exactly the scene that was saved, the dentines included (so the render is
// the same, and no dentine has to be built), or an error naming the file and the problem, and
// nothing changes. A session from a newer Opal is refused with a message that says so.

#include "opal/plugin/PluginRegistry.h"
#include "opal/scene/Scene.h"
#include "opal/util/Result.h"

#include <filesystem>
#include <string>

namespace opal {

// The version this Opal writes; it reads this one and older.
inline constexpr int session_format_version = 1;

Status saveSession(const std::filesystem::path& file, const Scene& scene);

// The environment map is loaded again from its file through the plugins; where that file is
// gone, the session still opens, unlit, and `warning` says why.
struct OpenedSession {
    Scene scene;
    std::string warning;
};
Result<OpenedSession> openSession(const std::filesystem::path& file, const PluginRegistry& plugins);

// The folder beside a session that holds its meshes: "crown.opal" -> "crown.opal-meshes".
std::filesystem::path sessionMeshFolder(const std::filesystem::path& file);

}  // namespace opal
