#pragma once
// The text format of stored blue-noise tiles (renderer/shading/blue_noise/blue_noise_64.txt):
// comment lines starting with '#', a line "size N", then N rows of N ranks separated by spaces.
// Rank r of N^2 becomes the uniform value (r + 0.5) / N^2 when the tile is used as a texture.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace glint::shading {

struct BlueNoiseTile {
    int size = 0;
    std::vector<std::uint32_t> ranks; // row-major, a permutation of 0 .. size^2 - 1
};

std::string formatBlueNoise(const BlueNoiseTile& tile, std::string_view header);

// Throws InputError naming `source` when the text is not a tile of this format.
BlueNoiseTile parseBlueNoise(std::string_view text, const std::string& source);

BlueNoiseTile readBlueNoise(const std::filesystem::path& path);

// The tile committed as blue_noise_64.txt, compiled into the binary.
BlueNoiseTile storedBlueNoise();

} // namespace glint::shading
