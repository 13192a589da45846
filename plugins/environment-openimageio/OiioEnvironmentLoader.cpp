#include "OiioEnvironmentLoader.h"

#include "opal/io/Image.h"

#include <algorithm>
#include <cmath>

namespace opal::environment {

Result<EnvironmentImage> OiioEnvironmentLoader::doLoad(const std::filesystem::path& file) const {
    auto image = readImage(file);
    if (!image) return makeError(image.error());
    if (image->width != 2 * image->height)
        return makeError("an equirectangular map is twice as wide as it is high; this one is " +
                         std::to_string(image->width) + "x" + std::to_string(image->height));
    if (image->channels < 3) return makeError("the map has " + std::to_string(image->channels) + " channels; RGB is needed");
    EnvironmentImage environment;
    environment.width = image->width;
    environment.height = image->height;
    environment.rgb.resize(static_cast<std::size_t>(image->width) * image->height * 3);
    std::size_t non_finite = 0;
    for (std::size_t p = 0; p < static_cast<std::size_t>(image->width) * image->height; ++p) {
        for (int c = 0; c < 3; ++c) {
            const float value = image->pixels[p * image->channels + c];
            if (!std::isfinite(value)) ++non_finite;
            environment.rgb[p * 3 + c] = std::isfinite(value) ? std::max(value, 0.f) : 0.f;
        }
    }
    if (non_finite > 0) return makeError(std::to_string(non_finite) + " pixel values are NaN or infinite");
    return environment;
}

}  // namespace opal::environment
