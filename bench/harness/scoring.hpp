#pragma once
// Scores a configuration's image against its scene's reference: HDR metrics on the linear EXR,
// LDR-FLIP on the previews (what a person sees), the Welch test's rejected fraction where both
// carry sample statistics, a scan for NaN/Inf/negative values, and a hash of the pixels for
// configurations that must stay bit-identical.

#include "image/image.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace glint::harness {

// {"flip", "flip_hdr", "relmse", "psnr", "ssim", "welch_reject", "mean_bias", "nan", "inf",
// "negative", "noise_floor": {"flip", "flip_hdr", "relmse"} of the reference, and
// "within_noise_floor": the names of the scores at or below it}.
// Writes <dir>/flip.png (LDR-FLIP heat map) and <dir>/reference.png; reads <dir>/preview.png.
nlohmann::json scoreAgainstReference(const image::Image& test, const image::Image& reference,
                                     const std::filesystem::path& dir);

// {"nan", "inf", "negative"}: pixel counts, for every image, scored or not.
nlohmann::json valueCounts(const image::Image& image);

// 16 hex digits over the size, channel names and every pixel value.
std::string imageHash(const image::Image& image);

} // namespace glint::harness
