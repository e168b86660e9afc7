#pragma once
// A compacted list of the pixels one stage of a pass works on, so that stage runs one invocation
// per listed pixel instead of one per pixel of the frame. lavapipe runs both sides of every
// branch for its whole SIMD group, so a pass whose work covers few pixels (glass, translucent
// surfaces) would otherwise pay for every pixel. A select stage appends the pixels
// (pipeline/pixel_list.glsl, appendPixel); the work stage then runs over them by an indirect
// dispatch (ComputeStage::dispatchOverList). Layout: a uvec4 (workgroups of 64 in x, 1, 1,
// pixel count), then one word per pixel, x | y << 16.

#include "gpu/resources.hpp"

namespace glint {

class PixelList {
public:
    // Room for every pixel of `extent`.
    PixelList(gpu::Context& gpu, vk::Extent2D extent);

    // Empties the list before the select stage appends to it.
    void reset(vk::CommandBuffer cmd) const;
    // Makes the appends visible to the indirect dispatch and the stage that reads the list.
    void finish(vk::CommandBuffer cmd) const;

    vk::Buffer buffer() const { return buffer_.handle(); }

private:
    gpu::Buffer buffer_;
};

} // namespace glint
