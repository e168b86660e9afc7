#include "image/components.hpp"

#include "core/error.hpp"

#include <algorithm>

namespace glint::image {

std::string pathComponentList() {
    std::string list;
    for (std::string_view name : kPathComponents)
        list += (list.empty() ? "" : ", ") + std::string(name);
    return list;
}

std::array<std::string, 3> componentChannels(std::string_view component) {
    const std::string prefix(component);
    return {prefix + ".R", prefix + ".G", prefix + ".B"};
}

Image componentImage(const Image& image, std::string_view component, const std::string& source) {
    if (std::find(kPathComponents.begin(), kPathComponents.end(), component) ==
        kPathComponents.end())
        throw InputError("unknown component '" + std::string(component) +
                         "' (known: " + pathComponentList() + ")");
    const std::array<std::string, 3> channels = componentChannels(component);
    for (const std::string& channel : channels)
        if (!image.findChannel(channel))
            throw InputError(source + ": has no channel '" + channel +
                             "' (a reference rendered before components were stored? "
                             "regenerate it with glint reference)");
    Image rgb = image.withChannels({channels.begin(), channels.end()});
    rgb.channels = {"R", "G", "B"};
    return rgb;
}

} // namespace glint::image
