#pragma once
// A ray-traced signal's trace at a rate below one ray per pixel (ray_rate.hpp) covers only the
// pixels that trace this frame (ray_rate_pattern.glsl); RateFill gives the others their value.

#include "pipeline/compute_stage.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <string>

namespace glint {

// The extent whose dispatch (8x8 groups) holds one invocation for each pixel of `frame` that
// traces in one frame at `period` pixels per ray, and fewer than 64 more per row of 1024 groups;
// the shader numbers its groups row by row (gbuffer.glsl).
vk::Extent2D tracedDispatchExtent(vk::Extent2D frame, std::uint32_t period);

class RateFill {
public:
    // `raw`: the signal's target; `sky`: its value on the sky.
    RateFill(gpu::Context& gpu, const std::string& raw, glm::vec4 sky, std::uint32_t period);

    // Nothing at one ray per pixel or more.
    void record(PassContext& context) const;

private:
    glm::vec4 sky_;
    std::uint32_t period_;
    ComputeStage stage_;
};

} // namespace glint
