#pragma once
// Image files through OpenImageIO. Writes go to a temporary name in the target directory and are
// renamed into place, so a failed write never leaves a partial file. Errors are InputError with a
// one-line message naming the file.

#include "image/image.hpp"

#include <filesystem>

namespace glint::image {

// Reads any format OpenImageIO understands. 8/16-bit files come back as floats in [0,1] holding
// the stored (sRGB-encoded) values; EXR holds linear values. Attributes of the file are kept.
Image readImage(const std::filesystem::path& path);

// Writes an OpenEXR file with every channel of the image in 32-bit floats and its attributes
// (ZIP compressed). Float, never half: references, whose block averages the Welch test compares
// below half's rounding, and statistics such as a firefly's variance, beyond half's range.
void writeExr(const Image& image, const std::filesystem::path& path);

// The display-encoded values, in [0,1] and rounded to 8 bits, that writePreviewPng stores for
// `image` (and readImage returns from that PNG). Throws std::invalid_argument without R, G, B.
Image displayPreview(const Image& image, float exposure = 0.0f);

// Writes an 8-bit sRGB PNG preview of a linear HDR image from its R, G, B channels with the
// display transform of the tonemap pass (shading/tonemap.glsl); `exposure` in stops.
void writePreviewPng(const Image& image, const std::filesystem::path& path, float exposure = 0.0f);

// Writes an image whose values are already display-encoded in [0,1] (heat maps) as 8-bit PNG.
void writeDisplayPng(const Image& image, const std::filesystem::path& path);

} // namespace glint::image
