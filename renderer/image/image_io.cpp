#include "image/image_io.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "shading/tonemap.glsl"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace glint::image {

namespace fs = std::filesystem;

namespace {

// A display value in [0,1] as the 8-bit code a PNG stores (non-finite values as 0).
std::uint8_t toByte(float value) {
    const float v = std::isfinite(value) ? std::clamp(value, 0.0f, 1.0f) : 0.0f;
    return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

std::string describeOiioError(std::string message) {
    message.erase(std::remove(message.begin(), message.end(), '\n'), message.end());
    return message.empty() ? std::string("unknown error") : message;
}

void copyAttributesFromSpec(const OIIO::ImageSpec& spec, Image& image) {
    for (const OIIO::ParamValue& param : spec.extra_attribs) {
        const OIIO::TypeDesc type = param.type();
        const std::string name = param.name().string();
        if (type == OIIO::TypeInt)
            image.attributes[name] = param.get_int();
        else if (type == OIIO::TypeFloat)
            image.attributes[name] = param.get_float();
        else if (type == OIIO::TypeString)
            image.attributes[name] = param.get_string();
    }
}

void copyAttributesToSpec(const Image& image, OIIO::ImageSpec& spec) {
    for (const auto& [name, value] : image.attributes) {
        if (const int* i = std::get_if<int>(&value))
            spec.attribute(name, *i);
        else if (const float* f = std::get_if<float>(&value))
            spec.attribute(name, *f);
        else
            spec.attribute(name, std::get<std::string>(value));
    }
}

void checkShape(const Image& image, const fs::path& path) {
    if (image.width <= 0 || image.height <= 0 || image.channels.empty() ||
        image.pixels.size() != image.pixelCount() * image.channels.size())
        throw InputError(path.string() + ": cannot write an empty or inconsistent image");
}

void writeWithOiio(const fs::path& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc dataType,
                   const void* data) {
    writeAtomically(path, [&](const fs::path& temporary) {
        auto output = OIIO::ImageOutput::create(temporary.string());
        if (!output)
            throw InputError(path.string() +
                             ": cannot write: " + describeOiioError(OIIO::geterror()));
        if (!output->open(temporary.string(), spec) || !output->write_image(dataType, data) ||
            !output->close())
            throw InputError(path.string() +
                             ": cannot write: " + describeOiioError(output->geterror()));
    });
}

} // namespace

Image readImage(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw InputError(path.string() + ": no such file");
    auto input = OIIO::ImageInput::open(path.string());
    if (!input)
        throw InputError(path.string() +
                         ": cannot read image: " + describeOiioError(OIIO::geterror()));
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1)
        throw InputError(path.string() + ": unsupported image shape");
    Image image(spec.width, spec.height, spec.channelnames);
    copyAttributesFromSpec(spec, image);
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
        throw InputError(path.string() +
                         ": cannot read pixels: " + describeOiioError(input->geterror()));
    input->close();
    return image;
}

void writeExr(const Image& image, const fs::path& path) {
    checkShape(image, path);
    OIIO::ImageSpec spec(image.width, image.height, image.channelCount(), OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channels;
    spec.alpha_channel = -1;
    if (auto alpha = image.findChannel("A"))
        spec.alpha_channel = *alpha;
    spec.attribute("compression", "zip");
    copyAttributesToSpec(image, spec);
    writeWithOiio(path, spec, OIIO::TypeDesc::FLOAT, image.pixels.data());
}

Image displayPreview(const Image& image, float exposure) {
    const auto r = image.findChannel("R"), g = image.findChannel("G"), b = image.findChannel("B");
    if (!r || !g || !b)
        throw std::invalid_argument("a preview needs R, G and B channels");
    Image display(image.width, image.height, {"R", "G", "B"});
    const int source[3] = {*r, *g, *b};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            glm::vec3 pixel;
            for (int c = 0; c < 3; ++c)
                pixel[c] = image.at(x, y, source[c]);
            const glm::vec3 encoded = shading::tonemapToDisplay(pixel, exposure);
            for (int c = 0; c < 3; ++c)
                display.at(x, y, c) = static_cast<float>(toByte(encoded[c])) / 255.0f;
        }
    return display;
}

void writePreviewPng(const Image& image, const fs::path& path, float exposure) {
    checkShape(image, path);
    if (!image.findChannel("R") || !image.findChannel("G") || !image.findChannel("B"))
        throw InputError(path.string() + ": a preview needs R, G and B channels");
    writeDisplayPng(displayPreview(image, exposure), path);
}

void writeDisplayPng(const Image& image, const fs::path& path) {
    checkShape(image, path);
    std::vector<std::uint8_t> bytes(image.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = toByte(image.pixels[i]);
    OIIO::ImageSpec spec(image.width, image.height, image.channelCount(), OIIO::TypeDesc::UINT8);
    spec.channelnames = image.channels;
    writeWithOiio(path, spec, OIIO::TypeDesc::UINT8, bytes.data());
}

} // namespace glint::image
