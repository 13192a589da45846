#include "opal/scene/ToothKind.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace opal {

std::string_view toString(ToothType type) {
    switch (type) {
        case ToothType::Incisor: return "incisor";
        case ToothType::Canine: return "canine";
        case ToothType::Premolar: return "premolar";
        case ToothType::Molar: return "molar";
    }
    return "molar";
}

std::string_view toString(Jaw jaw) { return jaw == Jaw::Upper ? "upper" : "lower"; }

std::optional<ToothType> toothTypeFromString(std::string_view text) {
    for (auto type : {ToothType::Incisor, ToothType::Canine, ToothType::Premolar, ToothType::Molar})
        if (text == toString(type)) return type;
    return std::nullopt;
}

std::optional<Jaw> jawFromString(std::string_view text) {
    if (text == "upper") return Jaw::Upper;
    if (text == "lower") return Jaw::Lower;
    return std::nullopt;
}

std::string_view toString(SurfaceRole role) {
    switch (role) {
        case SurfaceRole::Tooth: return "tooth";
        case SurfaceRole::Gingiva: return "gingiva";
        case SurfaceRole::CastBase: return "cast-base";
    }
    return "tooth";
}

std::optional<SurfaceRole> surfaceRoleFromString(std::string_view text) {
    for (auto role : {SurfaceRole::Tooth, SurfaceRole::Gingiva, SurfaceRole::CastBase})
        if (text == toString(role)) return role;
    return std::nullopt;
}

namespace {
std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}
bool contains(const std::string& haystack, std::string_view needle) {
    return haystack.find(needle) != std::string::npos;
}
}  // namespace

std::optional<ToothType> toothTypeNamedIn(std::string_view file_name) {
    const std::string name = lower(file_name);
    // "premolar" contains "molar": test it first.
    if (contains(name, "premolar") || contains(name, "bicuspid")) return ToothType::Premolar;
    if (contains(name, "molar")) return ToothType::Molar;
    if (contains(name, "canine") || contains(name, "cuspid")) return ToothType::Canine;
    if (contains(name, "incisor")) return ToothType::Incisor;
    return std::nullopt;
}

std::optional<Jaw> jawNamedIn(std::string_view file_name) {
    const std::string name = lower(file_name);
    if (contains(name, "upper") || contains(name, "maxill")) return Jaw::Upper;
    if (contains(name, "lower") || contains(name, "mandib")) return Jaw::Lower;
    return std::nullopt;
}

ToothType guessToothType(std::string_view file_name) { return toothTypeNamedIn(file_name).value_or(ToothType::Molar); }

Jaw guessJaw(std::string_view file_name) { return jawNamedIn(file_name).value_or(Jaw::Lower); }

}  // namespace opal
