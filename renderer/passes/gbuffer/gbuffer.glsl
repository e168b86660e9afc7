// Reading the G-buffer in later passes. The visibility target holds triangle + 1 (0: nothing,
// the sky) and barycentrics; the surface, with its whole layer stack and textures applied, is
// rebuilt from them by the same surface function the path tracer shades its hits with.
#ifndef GLINT_PASSES_GBUFFER_GLSL
#define GLINT_PASSES_GBUFFER_GLSL

#include "pipeline/frame_bindings.glsl"
#include "shading/surface.glsl"

bool gbufferIsSky(uvec4 visibility) { return visibility.x == 0u; }

// The camera ray of a pixel as the raster sampled it this frame.
vec3 gbufferViewDirection(ivec2 pixel) { return cameraRayDirection(frame.camera, pixelNdc(pixel)); }

Surface gbufferSurface(uvec4 visibility, ivec2 pixel) {
    return surfaceOfTriangle(gbufferViewDirection(pixel), visibility.x - 1u,
                             vec2(uintBitsToFloat(visibility.y), uintBitsToFloat(visibility.z)));
}

// Pixel `pixel` traces a ray this frame when it takes part in the rate's pattern: `period`
// 1, 2, 4, 8 or 16 pixels share one ray, chosen by a 4x4 ordered-dither (Bayer) matrix whose
// values modulo the period rotate through the frames, so each pixel is traced every `period`
// frames and, within each frame, the traced pixels are spread evenly.
bool tracedThisFrame(ivec2 pixel, uint period) {
    const uint bayer[16] = uint[16](0u, 8u, 2u, 10u, 12u, 4u, 14u, 6u, 3u, 11u, 1u, 9u, 15u, 7u,
                                    13u, 5u);
    uint rank = bayer[(pixel.y & 3) * 4 + (pixel.x & 3)];
    return rank % period == frame.frame.x % period;
}

#endif
