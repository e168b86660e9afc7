#include "passes/common/component_channels.hpp"

#include "image/components.hpp"

#include <array>
#include <cstring>

namespace glint {

void appendComponentChannels(gpu::Context& gpu, image::Image& image, gpu::Texture& target,
                             std::string_view component) {
    const std::vector<std::byte> bytes = gpu::readTexture(gpu, target);
    std::vector<float> rgba(bytes.size() / sizeof(float));
    std::memcpy(rgba.data(), bytes.data(), bytes.size());
    const auto names = image::componentChannels(component);
    if (image.findChannel(names[0])) {
        // Another pass rendered part of the component already: the parts add up.
        const std::size_t stride = image.channels.size();
        std::array<std::size_t, 3> index{};
        for (std::size_t c = 0; c < 3; ++c)
            index[c] = std::size_t(*image.findChannel(names[c]));
        for (std::size_t p = 0; p < image.pixelCount(); ++p)
            for (std::size_t c = 0; c < 3; ++c)
                image.pixels[p * stride + index[c]] += rgba[p * 4 + c];
        return;
    }
    std::vector<std::string> channels = image.channels;
    for (const std::string& channel : names)
        channels.push_back(channel);
    image::Image out(image.width, image.height, channels);
    const std::size_t before = image.channels.size(), after = channels.size();
    for (std::size_t p = 0; p < image.pixelCount(); ++p) {
        for (std::size_t c = 0; c < before; ++c)
            out.pixels[p * after + c] = image.pixels[p * before + c];
        for (std::size_t c = 0; c < 3; ++c)
            out.pixels[p * after + before + c] = rgba[p * 4 + c];
    }
    out.attributes = image.attributes;
    image = std::move(out);
}

} // namespace glint
