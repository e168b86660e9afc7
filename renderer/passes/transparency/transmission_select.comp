#version 460
#extension GL_GOOGLE_include_directive : require
// Lists the pixels of the pass's materials (glass for `transparency`, translucent surfaces for
// `translucency`) for the trace, which runs over that list only, and writes 0 (traced: the
// denoiser averages every pixel) to the raw signal of every other pixel.

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/gbuffer/gbuffer.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform writeonly image2D raw;
#define GLINT_PIXEL_LIST_BINDING (GLINT_PASS_BINDING + 2)
#include "pipeline/pixel_list.glsl"

// 1: glass (a Dielectric base), 0: translucent opaque surfaces.
layout(constant_id = 0) const uint kGlass = 1u;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    bool ours = false;
    if (!gbufferIsSky(visibility)) {
        Surface s = gbufferSurface(visibility, pixel);
        ours = kGlass != 0u ? s.transmissive : materialIsTranslucent(s.material);
    }
    appendPixel(ours, pixel);
    if (!ours)
        imageStore(raw, pixel, vec4(0.0, 0.0, 0.0, 1.0));
}
