// Reading the G-buffer in later passes. The visibility target holds triangle + 1 (0: nothing,
// the sky) and barycentrics; the surface, with its whole layer stack and textures applied, is
// rebuilt from them by the same surface function the path tracer shades its hits with.
#ifndef GLINT_PASSES_GBUFFER_GLSL
#define GLINT_PASSES_GBUFFER_GLSL

#include "pipeline/frame_bindings.glsl"
#include "passes/common/ray_rate_pattern.glsl"
#include "shading/surface.glsl"

bool gbufferIsSky(uvec4 visibility) { return visibility.x == 0u; }

// The camera ray of a pixel as the raster sampled it this frame.
vec3 gbufferViewDirection(ivec2 pixel) { return cameraRayDirection(frame.camera, pixelNdc(pixel)); }

Surface gbufferSurface(uvec4 visibility, ivec2 pixel) {
    return surfaceOfTriangle(gbufferViewDirection(pixel), visibility.x - 1u,
                             vec2(uintBitsToFloat(visibility.y), uintBitsToFloat(visibility.z)));
}

// This invocation's pixel in a dispatch (8x8 groups, numbered row by row; rated_trace.hpp) over
// the pixels that trace this frame at `period` pixels per ray (ray_rate_pattern.glsl). False where
// the invocation has none.
bool tracedPixelOfThisInvocation(uint period, out ivec2 pixel) {
    uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
    uint index = group * 64u + gl_LocalInvocationIndex;
    return tracedPixelOfInvocation(index, frame.frame.x, period, rateTiles(frameSize()), pixel) &&
           !outsideFrame(pixel);
}

#endif
