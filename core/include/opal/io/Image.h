#pragma once
// Images on the CPU and writing them with OpenImageIO.

#include "opal/util/Result.h"

#include <filesystem>
#include <vector>

namespace opal {

struct FloatImage {
    int width = 0;
    int height = 0;
    int channels = 4;
    std::vector<float> pixels;  // row-major, top row first
    float at(int x, int y, int c) const { return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c]; }
};

// The format follows the extension. PNG, JPEG and TIFF are written as 8-bit display code
// values (the image must already be display-referred, in [0,1]); EXR as half floats, as given.
// Written to a temporary file and renamed, so a failed write never leaves a partial image.
Status writeImage(const std::filesystem::path& file, const FloatImage& image);

Result<FloatImage> readImage(const std::filesystem::path& file);

bool isFloatImageFormat(const std::filesystem::path& file);  // .exr

}  // namespace opal
