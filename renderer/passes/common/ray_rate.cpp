#include "passes/common/ray_rate.hpp"

#include "core/error.hpp"

#include <cmath>

namespace glint {

SettingDefinition raysPerPixelSetting(const std::string& name) {
    return {name,
            SettingType::Float,
            1.0,
            0.0625,
            16.0,
            "rays per pixel: 1..16, or 0.5, 0.25, 0.125, 0.0625 (one ray per 2, 4, 8, 16 pixels on "
            "a rotating ordered-dither pattern)"};
}

std::pair<std::uint32_t, std::uint32_t> rayRate(const Settings& settings, const std::string& key) {
    const double rpp = settings.get(key);
    if (rpp >= 1.0 && std::floor(rpp) == rpp)
        return {static_cast<std::uint32_t>(rpp), 1u};
    for (std::uint32_t period : {2u, 4u, 8u, 16u})
        if (rpp == 1.0 / period)
            return {1u, period};
    throw InputError("setting '" + key + "': " + std::to_string(rpp) +
                     " rays per pixel is neither a whole number nor 1/2, 1/4, 1/8 or 1/16");
}

} // namespace glint
