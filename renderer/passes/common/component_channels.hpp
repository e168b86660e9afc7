#pragma once
// A pass that renders one path component (image/components.hpp) adds it to the output image as
// `<component>.R/G/B` channels, so sweeps score it against the reference's own component.

#include "gpu/resources.hpp"
#include "image/image.hpp"

#include <string_view>

namespace glint {

// Appends the RGB of `target` (RGBA32F, the image's size) as the component's channels, or adds
// it to them when the image has them already (two passes rendering parts of one component).
void appendComponentChannels(gpu::Context& gpu, image::Image& image, gpu::Texture& target,
                             std::string_view component);

} // namespace glint
