#pragma once
// The components a path-traced estimate is split into at its first vertex
// (shading/path_tracer.glsl): stored beside the full image as `<component>.R/G/B` channels, so
// one effect of the hybrid frame can be scored against its own ground truth.

#include "image/image.hpp"

#include <array>
#include <string>
#include <string_view>

namespace glint::image {

inline constexpr std::array<std::string_view, 4> kPathComponents = {"direct", "reflections", "gi",
                                                                    "transmission"};

// "direct, reflections, gi, transmission", for messages and help text.
std::string pathComponentList();

// The three channel names of a component: "<component>.R", ".G", ".B".
std::array<std::string, 3> componentChannels(std::string_view component);

// The component as an R, G, B image. `source` names the image in the InputError thrown when the
// component is unknown or the image lacks its channels.
Image componentImage(const Image& image, std::string_view component, const std::string& source);

} // namespace glint::image
