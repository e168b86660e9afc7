#pragma once
// Rays per pixel of the ray-traced passes: whole numbers 1..16, or a fraction 1/p that traces one
// ray per p pixels on a rotating ordered-dither pattern (passes/README.md).

#include "pipeline/settings.hpp"

#include <cstdint>
#include <string>
#include <utility>

namespace glint {

// The key `name` (e.g. "shadows.rpp") with its range and description.
SettingDefinition raysPerPixelSetting(const std::string& name);

// (rays per traced pixel, pixels per ray) of the setting `key`: (4, 1) for 4, (1, 8) for 1/8.
// Throws InputError for any other fraction.
std::pair<std::uint32_t, std::uint32_t> rayRate(const Settings& settings, const std::string& key);

} // namespace glint
