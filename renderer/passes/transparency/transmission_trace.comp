#version 460
#extension GL_GOOGLE_include_directive : require
// The transmission lobe of the pass's materials (glass for `transparency`, translucent surfaces
// for `translucency`), one path per pixel: a light sample through the lobe and one BSDF sample
// of it followed by the path tracer's estimator for `<pass>.depth` vertices, through every
// interface of the object (refraction, Fresnel, Beer-Lambert absorption inside glass; light
// passing through a thick translucent object and out), its lights MIS-weighted against the
// light sample: the reference's transmission component, estimated by the reference's own
// code. It runs over the pixels transmission_select.comp listed, which writes 0 to the others.
// Output: radiance, 1 (traced: the denoiser averages every pixel).

layout(local_size_x = 64) in;

#include "passes/gbuffer/gbuffer.glsl"
#include "shading/path_tracer.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform writeonly image2D raw;
#define GLINT_PIXEL_LIST_BINDING (GLINT_PASS_BINDING + 2)
#include "pipeline/pixel_list.glsl"

layout(push_constant) uniform Parameters {
    uvec4 tracing; // x: path vertices followed, y: the pass's random stream
} parameters;

// The path of a pixel of the pass's materials.
vec3 transmitted(Surface s, ivec2 pixel) {
    vec3 wo = -gbufferViewDirection(pixel);
    vec3 woLocal = surfaceToLocal(s, wo);
    Rng rng = makeRng(uint(pixel.y * frameSize().x + pixel.x), frame.frame.x,
                      frame.frame.y ^ parameters.tracing.y);
    uint rays = 0u;
    float misWeight;
    BsdfLobes light = directLightSample(sceneLights, s, wo, rng, rays, false, misWeight);
    vec3 radiance = light.transmission * misWeight;
    BsdfLobes f;
    BsdfSample b = sampleBsdfLobes(s.material, woLocal, nextFloat3(rng), f);
    vec3 weight = b.weight * lobeShares(f).transmission;
    if (b.valid && !isBlack(weight)) {
        vec3 direction = normalize(surfaceToWorld(s, b.wi));
        Ray ray;
        ray.origin = surfaceSpawnOrigin(s, direction);
        ray.tMin = 0.0;
        ray.direction = direction;
        ray.tMax = kDistantLight;
        PathRadiance path = traceRadiance(ray, rng, parameters.tracing.x, rays, b.pdf);
        radiance += weight * pathTotal(path);
    }
    return radiance;
}

void main() {
    ivec2 pixel;
    if (!listedPixel(gl_GlobalInvocationID.x, pixel))
        return;
    Surface s = gbufferSurface(imageLoad(visibilityTarget, pixel), pixel);
    imageStore(raw, pixel, vec4(transmitted(s, pixel), 1.0));
}
