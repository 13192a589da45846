#pragma once
// What kind of tooth a mesh is and where it sits: these choose the enamel thickness range
// (t_min, t_max of eq. 5) and the reference direction of the thickness interpolation.

#include <optional>
#include <string>
#include <string_view>

namespace opal {

enum class ToothType { Incisor = 1, Canine, Premolar, Molar };
enum class Jaw { Upper = 1, Lower };
// What a surface of a merged scan is: a tooth gets the layered model; gingiva and the cast base
// of a stone model get plain materials of their own (optics/PlainSurface.h) and no dentine.
enum class SurfaceRole { Tooth = 1, Gingiva, CastBase };

std::string_view toString(ToothType type);
std::string_view toString(Jaw jaw);
std::optional<ToothType> toothTypeFromString(std::string_view text);
std::optional<Jaw> jawFromString(std::string_view text);
std::string_view toString(SurfaceRole role);  // "tooth", "gingiva", "cast-base"
std::optional<SurfaceRole> surfaceRoleFromString(std::string_view text);

// A first guess from a scan's file name ("incisor_upper_central.stl" -> incisor, upper), which
// is how lab files are usually named; the user can change both.
ToothType guessToothType(std::string_view file_name);
Jaw guessJaw(std::string_view file_name);

}  // namespace opal
