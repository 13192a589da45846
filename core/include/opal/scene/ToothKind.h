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

// What a scan's file name says ("incisor_upper_central.stl" -> incisor, upper), where it names
// them; files from scanners are named by patient or order, so the shape decides first
// (ToothShape.h) and the name is a hint. The guesses fall back to molar and lower.
std::optional<ToothType> toothTypeNamedIn(std::string_view file_name);
std::optional<Jaw> jawNamedIn(std::string_view file_name);
ToothType guessToothType(std::string_view file_name);
Jaw guessJaw(std::string_view file_name);

}  // namespace opal
