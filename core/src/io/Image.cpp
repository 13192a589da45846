#include "opal/io/Image.h"

#include "opal/io/FileChecks.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <unistd.h>

namespace opal {

bool isFloatImageFormat(const std::filesystem::path& file) { return lowerExtension(file) == "exr"; }

Status writeImage(const std::filesystem::path& file, const FloatImage& image) {
    const std::string name = displayName(file);
    const std::string extension = lowerExtension(file);
    if (extension != "png" && extension != "jpg" && extension != "jpeg" && extension != "tif" &&
        extension != "tiff" && extension != "exr")
        return makeError(name + ": unknown image format '" + extension + "' (use .png, .jpg, .tif or .exr)");
    const bool is_float = extension == "exr";
    // JPEG has no alpha channel.
    const int channels = (extension == "jpg" || extension == "jpeg") ? std::min(image.channels, 3) : image.channels;

    std::filesystem::path temporary = file;
    temporary += ".tmp-" + std::to_string(::getpid()) + "." + extension;
    auto output = OIIO::ImageOutput::create(temporary.string());
    if (!output) return makeError(name + ": no image writer for '" + extension + "'");
    OIIO::ImageSpec spec(image.width, image.height, channels, is_float ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    if (channels == 4) spec.alpha_channel = 3;
    if (!is_float) spec.attribute("oiio:ColorSpace", "sRGB");
    if (!output->open(temporary.string(), spec)) return makeError(name + ": " + output->geterror());

    std::vector<float> pixels(static_cast<std::size_t>(image.width) * image.height * channels);
    for (std::size_t p = 0; p < static_cast<std::size_t>(image.width) * image.height; ++p)
        for (int c = 0; c < channels; ++c) {
            const float value = image.pixels[p * image.channels + c];
            pixels[p * channels + c] = is_float ? value : std::clamp(value, 0.f, 1.f);
        }
    const bool written = output->write_image(OIIO::TypeDesc::FLOAT, pixels.data());
    const std::string error = written ? std::string() : output->geterror();
    output->close();
    std::error_code ignored;
    if (!written) {
        std::filesystem::remove(temporary, ignored);
        return makeError(name + ": " + error);
    }
    return replaceWithTemporary(temporary, file);
}

Result<FloatImage> readImage(const std::filesystem::path& file) {
    const std::string name = displayName(file);
    if (auto readable = checkReadableFile(file); !readable) return makeError(readable.error());
    auto input = OIIO::ImageInput::open(file.string());
    if (!input) return makeError(name + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return makeError(name + ": the image has no pixels");
    if (static_cast<double>(spec.width) * spec.height * spec.nchannels > 1.0e9)
        return makeError(name + ": the image is too large (" + std::to_string(spec.width) + "x" +
                         std::to_string(spec.height) + ")");
    FloatImage image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
        return makeError(name + ": " + input->geterror());
    return image;
}

}  // namespace opal
