#pragma once
// In-memory image: interleaved 32-bit float channels plus named metadata attributes.
// This is the one image type every module exchanges (renderer output, references, metrics).

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace glint::image {

using AttributeValue = std::variant<int, float, std::string>;

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::string> channels;                // e.g. {"R","G","B","A","var.R",...}
    std::vector<float> pixels;                        // width * height * channels.size()
    std::map<std::string, AttributeValue> attributes; // written as EXR header attributes

    Image() = default;
    Image(int w, int h, std::vector<std::string> channelNames, float fill = 0.0f)
        : width(w)
        , height(h)
        , channels(std::move(channelNames))
        , pixels(static_cast<std::size_t>(w) * h * channels.size(), fill) {}

    int channelCount() const { return static_cast<int>(channels.size()); }
    std::size_t pixelCount() const { return static_cast<std::size_t>(width) * height; }

    std::size_t index(int x, int y, int c) const {
        return (static_cast<std::size_t>(y) * width + x) * channels.size() + c;
    }
    float& at(int x, int y, int c) { return pixels[index(x, y, c)]; }
    float at(int x, int y, int c) const { return pixels[index(x, y, c)]; }

    // Index of a channel by name, or nullopt if the image has no such channel.
    std::optional<int> findChannel(const std::string& name) const {
        for (std::size_t i = 0; i < channels.size(); ++i)
            if (channels[i] == name)
                return static_cast<int>(i);
        return std::nullopt;
    }

    // A copy with only the named channels, in that order (attributes kept); throws
    // std::out_of_range naming a missing channel.
    Image withChannels(const std::vector<std::string>& names) const {
        Image out(width, height, names);
        out.attributes = attributes;
        for (std::size_t c = 0; c < names.size(); ++c) {
            const std::optional<int> source = findChannel(names[c]);
            if (!source)
                throw std::out_of_range("image has no channel '" + names[c] + "'");
            for (std::size_t p = 0; p < pixelCount(); ++p)
                out.pixels[p * names.size() + c] = pixels[p * channels.size() + *source];
        }
        return out;
    }
};

} // namespace glint::image
