#version 460
#extension GL_GOOGLE_include_directive : require
// Spatial reconstruction at full resolution (after Stachowiak 2015): each pixel reuses the
// half-resolution hits of its sample set within a disk, as a ratio estimator (Heitz et al.
// 2018): (sum L w / sum w) times the pixel's specular albedo, estimated from samples of its own
// lobe. A hit's weight w is this pixel's specular sampling density towards it over the density
// it was drawn with: the sampler follows f cos closely, and its density, unlike the layered
// BRDF, costs a few GGX terms per hit once the layer probabilities are known. The disk follows
// the lobe's footprint; hits from another surface (depth) are left out. Where no neighbour
// weighs in (a mirror), the quad's own hit is taken; where there is no usable hit at all, the
// environment in the mirror direction fills the gap. Then one light sample through the
// specular lobe (specularLightSample), its visibility from the shadow and AO signals.
// Output: reconstructed (reflected radiance, relative variance of the hits' luminance),
// hitDistance (.x: weighted mean, for parallax reprojection; .y: the lobe's footprint in
// pixels, which bounds the cleanup's blur; .z: where this pixel traced the quad's ray, that
// ray's distance, else 0).

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/ao/sky_visibility.glsl"
#include "passes/gbuffer/gbuffer.glsl"
#include "passes/reflections/reconstruction_pattern.glsl"
#include "passes/reflections/reflections.glsl"
#include "shading/hybrid_lighting.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D rawColor;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform readonly image2D rawRay;
#include "passes/reflections/reflection_ray.glsl"
// Optional: white 1x1 images when the shadows or AO pass is off (read clamped).
layout(binding = GLINT_PASS_BINDING + 4, rgba32f) uniform readonly image2D shadows;
layout(binding = GLINT_PASS_BINDING + 5, rgba32f) uniform readonly image2D occlusion;
layout(binding = GLINT_PASS_BINDING + 6, rgba32f) uniform writeonly image2D reconstructed;
layout(binding = GLINT_PASS_BINDING + 7, rgba32f) uniform writeonly image2D hitDistance;
layout(binding = GLINT_PASS_BINDING + 8, r32f) uniform readonly image2D blueNoise;
layout(binding = GLINT_PASS_BINDING + 9, rgba32f) uniform readonly image2D splitSumTable;

#define GLINT_SPECULAR_ALBEDO_PARAMS
#define GLINT_SPECULAR_ALBEDO_ARGS
#define GLINT_SPECULAR_ALBEDO_TEXEL(x, y) imageLoad(splitSumTable, ivec2(x, y)).xyz
#include "shading/specular_albedo.glsl"

layout(push_constant) uniform Parameters {
    vec4 disk;    // x: radius in pixels, y: sharp lobes' alpha
    uvec4 counts; // x: samples (0: only the hit of the pixel's own quad), y: ray stride (2: half
                  // resolution), z: gap fill on, w: unused
    uvec4 layers; // x: rays per ray pixel (stored as in reflection_ray.glsl)
} parameters;

// Sharp reflectors trace their own rays (reflections.sharp): a constant, so that without them
// their branch is left out rather than run masked.
layout(constant_id = 0) const bool kSharpRays = false;

// The quad's blue-noise value, moved along the golden ratio each frame so the four classes
// rotate through time as well.
float quadNoise(ivec2 quad, uint frameIndex) {
    float noise = imageLoad(blueNoise, quad % imageSize(blueNoise)).x;
    return fract(noise + 0.61803398875 * float(frameIndex));
}

// Where a ray pixel's ray left from, relative to the resolved pixel's surface point: the
// traced pixel's view ray (tracedPixel, positionAtDepth) is affine in the ray pixel, so the
// gather steps it from ray pixel (0, 0) instead of rebuilding each tap's from its coordinates.
struct TapOrigins {
    vec3 cameraFromSurface; // camera position - the surface point
    vec3 firstView;         // unnormalised view ray of ray pixel (0, 0)'s traced pixel
    vec3 viewPerX;          // its change per ray pixel in x
    vec3 viewPerY;          // and in y
};

TapOrigins tapOrigins(vec3 surfacePoint, int stride) {
    TapOrigins t;
    t.cameraFromSurface = vec3(frame.camera.position) - surfacePoint;
    vec2 ndc = pixelNdc(tracedPixel(ivec2(0), frame.frame.x, stride));
    t.firstView = vec3(frame.camera.forward) + ndc.x * vec3(frame.camera.right) -
                  ndc.y * vec3(frame.camera.up);
    vec2 ndcPerRayPixel = 2.0 * float(stride) / vec2(frameSize());
    t.viewPerX = ndcPerRayPixel.x * vec3(frame.camera.right);
    t.viewPerY = -ndcPerRayPixel.y * vec3(frame.camera.up);
    return t;
}

// Ray `layer` of ray pixel `tap`'s contribution to `pixel`'s estimate: false when it cannot
// be used.
bool gatherHit(ivec2 tap, uint layer, ivec2 raySize, Surface s, SpecularLobes lobes, float depth,
               TapOrigins origins, out vec3 radiance, out float weight, out float distance) {
    ivec2 stored = tap + rayLayerOffset(layer, raySize);
    radiance = vec3(0.0);
    weight = 0.0;
    distance = 0.0;
    if (any(greaterThanEqual(stored, imageSize(rawRay))))
        return false;
    vec4 ray = imageLoad(rawRay, stored);
    vec4 colour = imageLoad(rawColor, stored);
    radiance = colour.rgb;
    distance = length(ray.xyz);
    if (ray.w <= 0.0 || abs(colour.w - depth) > 0.05 * depth)
        return false;
    vec3 direction = ray.xyz / distance;
    if (distance < kEscapedDistance * 0.5) {
        // Seen from this pixel's point: the direction to the same hit.
        vec3 view = origins.firstView + float(tap.x) * origins.viewPerX +
                    float(tap.y) * origins.viewPerY;
        vec3 toHit = origins.cameraFromSurface + view * colour.w + ray.xyz;
        distance = length(toHit);
        direction = toHit / max(distance, 1e-6);
    }
    weight = specularLobesPdf(lobes, surfaceToLocal(s, direction)) * ray.w;
    return weight > 0.0;
}

// The ray this frame traced from `pixel` itself, when its quad's layers hold it: layer 0 for
// the quad's traced pixel, layer `turn` for the pixel whose turn comes that many frames later.
bool ownSharpRay(ivec2 pixel, ivec2 quad, ivec2 raySize, float depth, out vec4 ray,
                 out vec4 colour) {
    ray = vec4(0.0);
    colour = vec4(0.0);
    for (uint turn = 0u; turn < 4u; ++turn) {
        if (sharpRayPixel(quad, frame.frame.x, turn) != pixel)
            continue;
        ivec2 stored = quad + rayLayerOffset(turn, raySize);
        if (any(greaterThanEqual(stored, imageSize(rawRay))))
            return false;
        ray = imageLoad(rawRay, stored);
        colour = imageLoad(rawColor, stored);
        return ray.w > 0.0 && abs(colour.w - depth) <= 0.05 * depth;
    }
    return false;
}

// Adds one light sample through the specular lobe (its visibility from the shadow and AO
// signals) to the reflected light and stores the reconstruction.
void finish(ivec2 pixel, uint pixelIndex, Surface s, vec3 wo, SpecularLobes lobes,
            vec3 reflected, float variance) {
    Rng rng = makeRng(pixelIndex, frame.frame.x, frame.frame.y ^ kResolveStream);
    vec3 u = vec3(nextFloat(rng), nextFloat(rng), nextFloat(rng));
    vec3 lightVisibility = vec3(GLINT_LOAD_CLAMPED(shadows, pixel).xy,
                                skyVisibility(GLINT_LOAD_CLAMPED(occlusion, pixel)));
    vec3 result = reflected + specularLightSample(sceneLights, s, wo, lobes, u, lightVisibility);
    imageStore(reconstructed, pixel, vec4(result, variance));
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    imageStore(hitDistance, pixel, vec4(0.0));
    if (gbufferIsSky(visibility)) {
        imageStore(reconstructed, pixel, vec4(0.0));
        return;
    }
    Surface s = gbufferSurface(visibility, pixel);
    vec3 wo = -gbufferViewDirection(pixel);
    vec3 woLocal = surfaceToLocal(s, wo);
    float depth = imageLoad(normalDepth, pixel).w;
    uint pixelIndex = uint(pixel.y * frameSize().x + pixel.x);
    vec3 albedo = tabulatedSpecularAlbedo(s.material, woLocal);
    if (albedo == vec3(0.0)) {
        imageStore(reconstructed, pixel, vec4(0.0));
        return;
    }
    int stride = int(parameters.counts.y);
    ivec2 raySize = (frameSize() + stride - 1) / stride;
    // Per quad and frame: which sample sets its pixels take and how the disk is turned.
    ivec2 quad = pixel >> 1;
    Rng quadRng =
        makeRng(uint(quad.y * raySize.x + quad.x), frame.frame.x, frame.frame.y ^ kResolveStream);
    uint set = reconstructionSet(pixel, quadNoise(quad, frame.frame.x));
    float angle = 2.0 * kPi * nextFloat(quadRng);

    // The disk shrinks to the lobe's footprint: the spread of the pixel's own quad's ray (its
    // lobe's solid angle is about 1 / pdf) over the hit distance, in pixels at this depth. A
    // sharp reflection reuses only hits next to it, a rough one the whole disk.
    ivec2 own = clamp(pixel / stride, ivec2(0), raySize - 1);
    vec4 ownRay = imageLoad(rawRay, own);
    float pixelWorld = 2.0 * depth * length(vec3(frame.camera.up)) / float(frameSize().y);
    float spread = length(ownRay.xyz) * sqrt(ownRay.w / kPi);
    float footprint = ownRay.w > 0.0 ? spread / pixelWorld : parameters.disk.x;
    float radius = clamp(footprint, 1.0, parameters.disk.x);
    // The quad's ray left from this very pixel: its distance tells the temporal stage whether
    // the reflected object changed.
    float ownDistance = ownRay.w > 0.0 && tracedPixel(own, frame.frame.x, stride) == pixel
                            ? min(length(ownRay.xyz), kEscapedDistance)
                            : 0.0;
    imageStore(hitDistance, pixel, vec4(0.0, footprint, ownDistance, 0.0));

    SpecularLobes lobes = specularLobes(s.material, woLocal);
    // Each branch below only chooses the reflected light; the light sample (finish) is taken
    // once after them: a CPU device runs every branch of a vector whose pixels disagree.
    vec4 sharpRay;
    vec4 sharpColour;
    bool sharp = kSharpRays && sharpReflector(visibility, parameters.disk.y) &&
                 ownSharpRay(pixel, own, raySize, depth, sharpRay, sharpColour);
    vec3 sum = vec3(0.0);
    float weightSum = 0.0;
    float luminanceSquares = 0.0;
    float distanceSum = 0.0;
    // A sharp reflector at half resolution that traced this very pixel's ray gathers nothing:
    // no neighbour's direction is close enough to reuse.
    uint samples = sharp ? 0u : max(parameters.counts.x, 1u);
    SpiralWalk walk = startSpiral(set, angle);
    TapOrigins origins = tapOrigins(s.position, stride);
    float rayPixelsPerPixel = 1.0 / float(stride); // exact: stride is 1 or 2
    for (uint k = 0u; k < samples; ++k, stepSpiral(walk)) {
        vec2 offset = parameters.counts.x == 0u ? vec2(0.0) : spiralPoint(walk) * radius;
        ivec2 tap = clamp(ivec2(floor((vec2(pixel) + 0.5 + offset) * rayPixelsPerPixel)),
                          ivec2(0), raySize - 1);
        for (uint layer = 0u; layer < parameters.layers.x; ++layer) {
            vec3 radiance;
            float weight;
            float distance;
            if (!gatherHit(tap, layer, raySize, s, lobes, depth, origins, radiance, weight,
                           distance))
                continue;
            sum += radiance * weight;
            weightSum += weight;
            luminanceSquares += weight * luminance(radiance) * luminance(radiance);
            distanceSum += weight * min(distance, kEscapedDistance);
        }
    }
    vec3 reflected;
    float variance = 0.0;
    if (sharp) {
        float distance = length(sharpRay.xyz);
        float footprint = distance * sqrt(sharpRay.w / kPi) / pixelWorld;
        imageStore(hitDistance, pixel,
                   vec4(min(distance, kEscapedDistance), footprint, ownDistance, 0.0));
        reflected = sharpColour.rgb;
    } else if (weightSum > 0.0) {
        reflected = sum / weightSum;
        // Relative to the mean's square: the cleanup's threshold holds for bright and dark alike.
        float meanLuminance = luminance(reflected);
        variance = max(luminanceSquares / weightSum - meanLuminance * meanLuminance, 0.0) /
                   (meanLuminance * meanLuminance + 1e-4);
        imageStore(hitDistance, pixel,
                   vec4(distanceSum / weightSum, footprint, ownDistance, 0.0));
    } else if (ownRay.w > 0.0 && abs(imageLoad(rawColor, own).w - depth) <= 0.05 * depth) {
        // A lobe too narrow to weigh neighbours' directions by (a mirror): the quad's own hit.
        reflected = imageLoad(rawColor, own).rgb;
    } else if (parameters.counts.z != 0u) {
        // Gap fill: nothing usable nearby.
        reflected = environmentRadiance(sceneLights, reflect(-wo, s.normal));
    } else {
        reflected = vec3(0.0);
    }
    finish(pixel, pixelIndex, s, wo, lobes, reflected * albedo, variance);
}
