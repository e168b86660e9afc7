#version 460
#extension GL_GOOGLE_include_directive : require
// Reflection ray generation and screen-space reflection. Each of a ray pixel's rays
// (reflection_ray.glsl; with reflections.sharp, also the rays of a sharp reflector's other
// three quad pixels, in layers 1 to 3) is first marched through the depth pyramid (screen_space_march.glsl).
// A screen-space hit stands in for a traced one where its light is known and seen alike from
// every direction: the frame's colour at the hit (direct light, GI, emission-free, opaque)
// plus last frame's reflections there, reprojected, as long as those carry at most
// `maxSpecular` of it (they depend on the direction the hit is seen from). Every other ray is
// listed for the trace stage; with reflections.ssr off, all are.
// Output: colour (radiance, depth of the traced pixel) and ray (direction x hit distance,
// 1/pdf; 1/pdf = 0: no ray) for the screen-space hits; for the listed rays colour (origin,
// depth) and ray (direction, pdf), the trace stage's input; the depth alone for the rest.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D colour;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform readonly image2D motion;
layout(binding = GLINT_PASS_BINDING + 4, rgba32f) uniform readonly image2D previousReflections;
layout(binding = GLINT_PASS_BINDING + 5, rgba32f) uniform writeonly image2D rawColor;
layout(binding = GLINT_PASS_BINDING + 6, rgba32f) uniform writeonly image2D rawRay;
layout(binding = GLINT_PASS_BINDING + 7, r32f) uniform readonly image2D depthPyramid;
#define GLINT_PIXEL_LIST_BINDING (GLINT_PASS_BINDING + 8)
#include "pipeline/pixel_list.glsl"

#include "passes/reflections/reflection_ray.glsl"
#include "passes/reflections/screen_space_march.glsl"

layout(push_constant) uniform Parameters {
    vec4 sampling; // x: sample bias, y: thickness, z: max specular share, w: sharp lobes' alpha
    ivec4 rays;    // x: stride, yz: ray image size, w: march steps (0: no screen-space march)
    uvec4 layers;  // x: rays per ray pixel, y: last frame's reflections valid, z: layers
                   // (x, or 4 with sharp reflectors' own rays in layers 1 to 3)
} parameters;

// The light leaving the surface at `pixel` towards the reflecting point, if screen space knows
// it well enough.
bool screenSpaceRadiance(ivec2 pixel, out vec3 radiance) {
    radiance = vec3(0.0);
    if (parameters.layers.y == 0u)
        return false;
    // Light sampled by the resolve (emitters), or seen through (glass, translucent sheets),
    // depends on more than the frame's colour shows. Its material tells, without the surface:
    // an emission factor above zero counts as emitting whatever its texture and side.
    TriangleData triangle = sceneTriangle(imageLoad(visibilityTarget, pixel).x - 1u);
    Material m = sceneMaterial(uint(triangle.info.x + 0.5));
    if (luminance(vec3(m.emission)) > 0.0 || materialIsTransmissive(m) || materialIsTranslucent(m))
        return false;
    vec2 previous = vec2(pixel) + vec2(0.5) + imageLoad(motion, pixel).xy;
    ivec2 tap = ivec2(floor(previous));
    if (any(lessThan(tap, ivec2(0))) || any(greaterThanEqual(tap, frameSize())))
        return false;
    vec4 reflected = imageLoad(previousReflections, tap);
    vec3 diffuse = imageLoad(colour, pixel).rgb;
    radiance = diffuse + reflected.rgb;
    return reflected.w > 0.0 &&
           luminance(reflected.rgb) <= parameters.sampling.z * luminance(radiance);
}

// One invocation per ray: the dispatch covers the ray image once per layer, stacked in y.
void main() {
    ivec2 raySize = parameters.rays.yz;
    ivec2 invocation = ivec2(gl_GlobalInvocationID.xy);
    uint layer = uint(invocation.y / raySize.y);
    ivec2 rayPixel = ivec2(invocation.x, invocation.y % raySize.y);
    ivec2 stored = rayPixel + rayLayerOffset(layer, raySize);
    // On a frame of odd size the last column (row) of ray pixels has no room for layers 1 to 3.
    bool inside = invocation.x < raySize.x && layer < parameters.layers.z &&
                  all(lessThan(stored, imageSize(rawRay)));
    ReflectionRay r;
    r.depth = 0.0; // a sharp layer's pixel that is no sharp reflector leaves it unread
    ivec2 from;
    uint sampleIndex;
    bool hasRay = inside &&
                  reflectionRayPixel(rayPixel, layer, parameters.layers.x, parameters.rays.x,
                                     parameters.sampling.w, from, sampleIndex) &&
                  reflectionRayAt(from, sampleIndex, parameters.sampling.x, r);
    bool resolved = false;
    if (hasRay && parameters.rays.w > 0) {
        ivec2 hit;
        vec3 radiance;
        if (marchScreenSpace(r.surface.position, r.ray.direction, parameters.sampling.y,
                             parameters.rays.w, hit) &&
            screenSpaceRadiance(hit, radiance)) {
            resolved = true;
            vec3 toHit = positionAtDepth(hit, imageLoad(normalDepth, hit).w) - r.surface.position;
            imageStore(rawColor, stored, vec4(radiance, r.depth));
            imageStore(rawRay, stored, vec4(r.ray.direction * length(toHit), 1.0 / r.pdf));
        }
    }
    // Every invocation appends (a subgroup operation), listed or not.
    appendPixel(hasRay && !resolved, stored);
    // A listed ray leaves its origin and direction for the trace stage, which replaces them
    // with what it finds. A sharp layer is read only for a sharp reflector's pixel, which
    // always writes it (its depth is set).
    if (inside && !resolved && (layer < parameters.layers.x || r.depth > 0.0)) {
        imageStore(rawColor, stored, vec4(hasRay ? r.ray.origin : vec3(0.0), r.depth));
        imageStore(rawRay, stored, hasRay ? vec4(r.ray.direction, r.pdf) : vec4(0.0));
    }
}
