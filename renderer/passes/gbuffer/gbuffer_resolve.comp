#version 460
#extension GL_GOOGLE_include_directive : require
// Resolves the visibility target into the attributes the screen-space stages read: shading
// normal and view depth, geometric normal, and motion to the previous frame.

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/gbuffer/gbuffer.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform writeonly image2D normalDepth; // xyz: shading normal, w: depth (0: sky)
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform writeonly image2D geometry;    // xyz: geometric normal, w: 1 if a surface
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform writeonly image2D motion;      // xy: previous - current pixel position, z: previous depth

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    vec2 size = vec2(frameSize());
    // Unjittered pixel position of the centre, so TAA's history lines up frame to frame.
    vec2 current = vec2(pixel) + vec2(0.5) - frame.jitter.xy;
    if (gbufferIsSky(visibility)) {
        // Infinitely far: only the camera's rotation moves it.
        vec3 direction = gbufferViewDirection(pixel);
        vec3 previousNdc = projectToNdc(frame.previousCamera, vec3(frame.previousCamera.position) + direction);
        imageStore(normalDepth, pixel, vec4(0.0));
        imageStore(geometry, pixel, vec4(0.0));
        imageStore(motion, pixel, vec4(ndcToPixel(previousNdc.xy, size) - current, 0.0, 0.0));
        return;
    }
    Surface s = gbufferSurface(visibility, pixel);
    float depth = projectToNdc(frame.camera, s.position).z;
    // Where this point of its instance was a frame ago: camera and object motion.
    uint instance = uint(GLINT_TRIANGLE(visibility.x - 1u).info.z);
    vec3 previousPosition = (sceneToPreviousFrame[instance] * vec4(s.position, 1.0)).xyz;
    vec3 previous = projectToNdc(frame.previousCamera, previousPosition);
    imageStore(normalDepth, pixel, vec4(s.normal, depth));
    imageStore(geometry, pixel, vec4(s.geometricNormal, 1.0));
    imageStore(motion, pixel, vec4(ndcToPixel(previous.xy, size) - current, previous.z, 0.0));
}
