#include "OpalOcioConfig.h"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <cstdlib>

namespace OCIO = OCIO_NAMESPACE;

namespace opal::display {

namespace {

// Linear Rec.709 / sRGB primaries to CIE XYZ, D65 (IEC 61966-2-1), and Display P3 (P3 primaries,
// D65 white) to XYZ (SMPTE EG 432-1). Rows are output channels.
const double rec709_to_xyz[9] = {0.4123908, 0.3575843, 0.1804808, 0.2126390, 0.7151687,
                                 0.0721923, 0.0193308, 0.1191948, 0.9505322};
const double p3d65_to_xyz[9] = {0.4865709, 0.2656677, 0.1982173, 0.2289746, 0.6917385,
                                0.0792869, 0.0000000, 0.0451134, 1.0439444};

OCIO::MatrixTransformRcPtr matrix(const double rows[9], bool invert) {
    glm::dmat3 m;  // glm is column-major: m[column][row]
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[c][r] = rows[r * 3 + c];
    if (invert) m = glm::inverse(m);
    double m44[16] = {0};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m44[r * 4 + c] = m[c][r];
    m44[15] = 1.0;
    auto transform = OCIO::MatrixTransform::Create();
    transform->setMatrix(m44);
    return transform;
}

OCIO::BuiltinTransformRcPtr builtin(const char* style, OCIO::TransformDirection direction = OCIO::TRANSFORM_DIR_FORWARD) {
    auto transform = OCIO::BuiltinTransform::Create();
    transform->setStyle(style);
    transform->setDirection(direction);
    return transform;
}

// XYZ (display-referred, D65) to the display's code values.
OCIO::GroupTransformRcPtr encodeFor(const char* display) {
    auto group = OCIO::GroupTransform::Create();
    const std::string name = display;
    if (name == "sRGB") {
        group->appendTransform(builtin("DISPLAY - CIE-XYZ-D65_to_sRGB"));
    } else if (name == "Rec.709") {
        group->appendTransform(builtin("DISPLAY - CIE-XYZ-D65_to_REC.1886-REC.709"));
    } else {  // Display P3: P3-D65 primaries with the sRGB transfer function
        group->appendTransform(matrix(p3d65_to_xyz, true));
        auto curve = OCIO::ExponentWithLinearTransform::Create();
        curve->setGamma({2.4, 2.4, 2.4, 1.0});
        curve->setOffset({0.055, 0.055, 0.055, 0.0});
        curve->setDirection(OCIO::TRANSFORM_DIR_INVERSE);  // linear -> encoded
        group->appendTransform(curve);
    }
    return group;
}

OCIO::ColorSpaceRcPtr displaySpace(const std::string& name, const char* display, bool filmic) {
    auto space = OCIO::ColorSpace::Create();
    space->setName(name.c_str());
    space->setFamily("Display");
    space->setBitDepth(OCIO::BIT_DEPTH_F32);
    auto from_reference = OCIO::GroupTransform::Create();
    from_reference->appendTransform(matrix(rec709_to_xyz, false));
    if (filmic) {
        // XYZ -> ACES2065-1, then ACES 1.0 SDR video: a film-like shoulder instead of a clip.
        from_reference->appendTransform(builtin("UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD", OCIO::TRANSFORM_DIR_INVERSE));
        from_reference->appendTransform(builtin("ACES-OUTPUT - ACES2065-1_to_CIE-XYZ-D65 - SDR-VIDEO_1.0"));
    }
    from_reference->appendTransform(encodeFor(display));
    space->setTransform(from_reference, OCIO::COLORSPACE_DIR_FROM_REFERENCE);
    return space;
}

}  // namespace

OCIO::ConstConfigRcPtr buildOpalConfig() {
    auto config = OCIO::Config::Create();
    config->setMajorVersion(2);
    config->setMinorVersion(1);
    config->setDescription("Opal: scene-linear Rec.709 to sRGB, Display P3 and Rec.709 displays");
    auto linear = OCIO::ColorSpace::Create();
    linear->setName("Linear Rec.709");
    linear->setFamily("Scene-linear");
    linear->setBitDepth(OCIO::BIT_DEPTH_F32);
    linear->setIsData(false);
    config->addColorSpace(linear);
    config->setRole(OCIO::ROLE_SCENE_LINEAR, "Linear Rec.709");
    config->setRole(OCIO::ROLE_DEFAULT, "Linear Rec.709");
    for (const char* display : {"sRGB", "Display P3", "Rec.709"}) {
        const std::string standard = std::string(display) + " - Standard", filmic = std::string(display) + " - Filmic";
        config->addColorSpace(displaySpace(standard, display, false));
        config->addColorSpace(displaySpace(filmic, display, true));
        config->addDisplayView(display, "Standard", standard.c_str(), "");
        config->addDisplayView(display, "Filmic", filmic.c_str(), "");
    }
    config->setActiveDisplays("sRGB, Display P3, Rec.709");
    config->setActiveViews("Standard, Filmic");
    return config;
}

OCIO::ConstConfigRcPtr loadConfig() {
    if (const char* path = std::getenv("OCIO"); path && *path) return OCIO::Config::CreateFromFile(path);
    return buildOpalConfig();
}

}  // namespace opal::display
