// What every hybrid compute pass binds first: the scene (bindings 0..12, see
// gpu_scene_bindings.glsl) and the frame constants (binding 13). A pass's own bindings start at
// GLINT_PASS_BINDING (FrameResources::kFirstPassBinding).
#ifndef GLINT_PIPELINE_FRAME_BINDINGS_GLSL
#define GLINT_PIPELINE_FRAME_BINDINGS_GLSL

#define GLINT_SCENE_BINDING 0
#include "pipeline/gpu_scene_bindings.glsl"
#include "shading/camera.glsl"

#define GLINT_PASS_BINDING 14

layout(binding = 13, std430) readonly buffer Frame { FrameConstants frame; };

ivec2 frameSize() { return ivec2(frame.frame.zw); }

bool outsideFrame(ivec2 pixel) { return pixel.x >= frameSize().x || pixel.y >= frameSize().y; }

// Normalised device coordinates of a pixel's centre as this frame's raster sampled it.
vec2 pixelNdc(ivec2 pixel) {
    return (vec2(pixel) + vec2(0.5) - frame.jitter.xy) / vec2(frameSize()) * 2.0 - 1.0;
}

// An optional target whose writer may be off is a 1x1 fallback: clamped loads read its value.
#define GLINT_LOAD_CLAMPED(image, pixel) imageLoad(image, min(pixel, imageSize(image) - 1))

#endif
