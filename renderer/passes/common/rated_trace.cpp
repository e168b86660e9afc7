#include "passes/common/rated_trace.hpp"

#include "passes/common/rate_fill.comp.h"
#include "passes/common/ray_rate_pattern.glsl"

#include <algorithm>

namespace glint {

namespace {

struct FillParameters {
    glm::vec4 sky;
    glm::uvec4 rate;
};

constexpr std::uint32_t kGroupSide = 8; // the traces' 8x8 groups
constexpr std::uint32_t kGroupInvocations = kGroupSide * kGroupSide;
constexpr std::uint32_t kGroupsPerRow = 1024;

} // namespace

vk::Extent2D tracedDispatchExtent(vk::Extent2D frame, std::uint32_t period) {
    const glm::ivec2 tiles = shading::rateTiles(glm::ivec2(frame.width, frame.height));
    const std::uint32_t invocations = shading::tracedInvocations(tiles, period);
    const std::uint32_t groups = (invocations + kGroupInvocations - 1) / kGroupInvocations;
    // Rows of at most kGroupsPerRow groups (a dispatch's count per dimension is limited), as even
    // as can be so that at most one group per row goes unused.
    const std::uint32_t rows = std::max(1u, (groups + kGroupsPerRow - 1) / kGroupsPerRow);
    const std::uint32_t perRow = (groups + rows - 1) / rows;
    return {perRow * kGroupSide, rows * kGroupSide};
}

RateFill::RateFill(gpu::Context& gpu, const std::string& raw, glm::vec4 sky, std::uint32_t period)
    : sky_(sky)
    , period_(period)
    , stage_(gpu, passes_common_rate_fill_comp, {"gbuffer.visibility", raw},
             {.pushConstantBytes = sizeof(FillParameters)}) {}

void RateFill::record(PassContext& context) const {
    if (period_ == 1)
        return;
    stage_.dispatch(context, FillParameters{sky_, glm::uvec4(period_, 0u, 0u, 0u)},
                    context.resources.extent);
}

} // namespace glint
