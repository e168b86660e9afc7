// The path-tracing estimator shared by the CPU reference (Embree rays) and the GPU path
// tracer (BVH compute traversal): next-event estimation at every vertex with multiple
// importance sampling (power heuristic) against BSDF sampling, Beer-Lambert absorption inside
// glass, Russian roulette from the third vertex. The includer provides, besides the accessors of
// surface.glsl and lights.glsl, GLINT_TRACE_CLOSEST(ray) -> Hit and GLINT_TRACE_ANY(ray) -> bool.
#ifndef GLINT_SHADING_PATH_TRACER_GLSL
#define GLINT_SHADING_PATH_TRACER_GLSL

#include "shading/lights.glsl"
#include "shading/surface.glsl"

GLINT_SHADING_BEGIN

const uint kRouletteDepth = 3u;

GLINT_FN vec3 nextFloat3(INOUT(Rng) rng) {
    float x = nextFloat(rng);
    float y = nextFloat(rng);
    float z = nextFloat(rng);
    return vec3(x, y, z);
}

GLINT_FN bool isBlack(IN(vec3) c) {
    return c.x <= 0.0f && c.y <= 0.0f && c.z <= 0.0f;
}

// Light arriving at `surface` towards `wo` by next-event estimation, lobe by lobe; MIS-weighted
// against BSDF sampling when the caller also follows BSDF samples into lights
// (`misWeighted`), else the whole estimate. `misWeight` is that weight (power heuristic), for
// callers that follow only some lobes' samples.
GLINT_FN BsdfLobes directLightSample(GLINT_SCENE_PARAMS IN(SceneLights) lights, IN(Surface) surface,
                                     IN(vec3) wo, INOUT(Rng) rng, INOUT(uint) rays,
                                     bool misWeighted, OUT(float) misWeight) {
    misWeight = 0.0f;
    LightSample light = sampleLight(GLINT_SCENE_ARGS lights, surface.position, nextFloat3(rng));
    if (!light.valid || isBlack(light.radiance))
        return noLobes();
    vec3 woLocal = surfaceToLocal(surface, wo);
    vec3 wiLocal = surfaceToLocal(surface, light.direction);
    BsdfLobes f = evaluateBsdfLobes(surface.material, woLocal, wiLocal);
    if (isBlack(lobeSum(f)))
        return noLobes();
    Ray shadow;
    shadow.origin = surfaceSpawnOrigin(surface, light.direction);
    shadow.tMin = 0.0f;
    shadow.direction = light.direction;
    shadow.tMax = light.distant ? light.distance : light.distance * (1.0f - 1e-4f);
    rays++;
    if (GLINT_TRACE_ANY(shadow))
        return noLobes();
    misWeight =
        light.delta ? 1.0f : powerHeuristic(light.pdf, bsdfPdf(surface.material, woLocal, wiLocal));
    float weight = misWeighted ? misWeight : 1.0f;
    return scaledLobes(f, abs(wiLocal.z) * light.radiance * (weight / light.pdf));
}

GLINT_FN BsdfLobes directLight(GLINT_SCENE_PARAMS IN(SceneLights) lights, IN(Surface) surface,
                               IN(vec3) wo, INOUT(Rng) rng, INOUT(uint) rays, bool misWeighted) {
    float misWeight;
    return directLightSample(GLINT_SCENE_ARGS lights, surface, wo, rng, rays, misWeighted,
                             misWeight);
}

// One path's estimate split at its first vertex (x1), into components that sum to the whole:
// `direct` is emission at x1 (or the environment a camera ray escapes to) plus light reaching x1
// straight from a light through its diffuse lobe; `gi` is the rest of what its diffuse lobe
// scatters (two or more bounces); `reflections` and `transmission` are everything its specular
// and transmission lobes scatter.
struct PathRadiance {
    vec3 direct;
    vec3 reflections;
    vec3 gi;
    vec3 transmission;
    float firstDistance; // along the first ray to x1; kDistantLight when it escapes
};

GLINT_FN vec3 pathTotal(IN(PathRadiance) p) {
    return p.direct + p.reflections + p.gi + p.transmission;
}

// Each lobe's share of f, channel by channel (0 where f is).
GLINT_FN BsdfLobes lobeShares(IN(BsdfLobes) f) {
    vec3 total = lobeSum(f);
    vec3 inverse =
        vec3(total.x > 0.0f ? 1.0f / total.x : 0.0f, total.y > 0.0f ? 1.0f / total.y : 0.0f,
             total.z > 0.0f ? 1.0f / total.z : 0.0f);
    return scaledLobes(f, inverse);
}

// Books `c`, found beyond x1, under the lobe of x1 that the path left by (`shares`); light
// reached straight from x1 through its diffuse lobe is direct light, not GI.
GLINT_FN void addBeyondFirstVertex(INOUT(PathRadiance) p, IN(BsdfLobes) shares, IN(vec3) c,
                                   bool straightFromFirstVertex) {
    if (straightFromFirstVertex)
        p.direct += c * shares.diffuse;
    else
        p.gi += c * shares.diffuse;
    p.reflections += c * shares.specular;
    p.transmission += c * shares.transmission;
}

// One path's estimate of the radiance arriving along `ray`, by component; `rays` counts rays
// traced. `firstRayPdf` is the density `ray` was sampled with where the caller also samples
// lights towards its origin (a reflection ray), so the lights it reaches are MIS-weighted; 0
// for a camera ray.
GLINT_FN PathRadiance traceRadiance(GLINT_SCENE_PARAMS IN(Ray) cameraRay, INOUT(Rng) rng,
                                    uint maxDepth, INOUT(uint) rays, float firstRayPdf) {
    SceneLights lights = GLINT_LIGHTS();
    Ray ray = cameraRay;
    PathRadiance radiance;
    radiance.direct = vec3(0.0f);
    radiance.reflections = vec3(0.0f);
    radiance.gi = vec3(0.0f);
    radiance.transmission = vec3(0.0f);
    radiance.firstDistance = kDistantLight;
    BsdfLobes shares = noLobes(); // of x1's lobes in the path's throughput, from x2 on
    vec3 throughput = vec3(1.0f);
    float previousBsdfPdf = firstRayPdf; // 0 at the camera: nothing to weigh against
    vec3 previousPosition = ray.origin;
    for (uint depth = 0u; depth < maxDepth; ++depth) {
        Hit hit = GLINT_TRACE_CLOSEST(ray);
        rays++;
        if (hit.instance == kNoHit) {
            float weight =
                previousBsdfPdf > 0.0f
                    ? powerHeuristic(previousBsdfPdf, distantLightPdf(lights, ray.direction))
                    : 1.0f;
            vec3 c = throughput * escapedRadiance(lights, ray.direction) * weight;
            if (depth == 0u)
                radiance.direct += c;
            else
                addBeyondFirstVertex(radiance, shares, c, depth == 1u);
            break;
        }
        if (depth == 0u)
            radiance.firstDistance = hit.t;
        Surface surface = surfaceAt(GLINT_SCENE_ARGS ray, hit);
        // Leaving a glass object from inside: the segment crossed its absorbing interior.
        if (surface.transmissive && dot(ray.direction, surface.geometricNormal) > 0.0f)
            throughput *= interiorTransmittance(surface.material, hit.t);
        vec3 wo = -normalize(ray.direction);
        if (surface.emitting) {
            float lightPdf =
                areaLightPdf(GLINT_SCENE_ARGS lights, previousPosition, surface.position,
                             surface.geometricNormal, surface.emissiveIndex);
            float weight =
                previousBsdfPdf > 0.0f ? powerHeuristic(previousBsdfPdf, lightPdf) : 1.0f;
            vec3 c = throughput * surface.emission * weight;
            if (depth == 0u)
                radiance.direct += c;
            else
                addBeyondFirstVertex(radiance, shares, c, depth == 1u);
        }
        BsdfLobes light = directLight(GLINT_SCENE_ARGS lights, surface, wo, rng, rays, true);
        if (depth == 0u) {
            light = scaledLobes(light, throughput);
            radiance.direct += light.diffuse;
            radiance.reflections += light.specular;
            radiance.transmission += light.transmission;
        } else {
            addBeyondFirstVertex(radiance, shares, throughput * lobeSum(light), false);
        }

        // The last vertex the path may have: no direction to sample (a layered sample with its
        // pdf and lobes costs about as much as the rest of the vertex).
        if (depth + 1u >= maxDepth)
            break;
        vec3 woLocal = surfaceToLocal(surface, wo);
        BsdfLobes f;
        BsdfSample bsdf = sampleBsdfLobes(surface.material, woLocal, nextFloat3(rng), f);
        if (!bsdf.valid || isBlack(bsdf.weight))
            break;
        if (depth == 0u)
            shares = lobeShares(f);
        throughput *= bsdf.weight;
        vec3 direction = normalize(surfaceToWorld(surface, bsdf.wi));
        previousBsdfPdf = bsdf.pdf;
        previousPosition = surface.position;
        ray.origin = surfaceSpawnOrigin(surface, direction);
        ray.tMin = 0.0f;
        ray.direction = direction;
        ray.tMax = kDistantLight;
        if (depth + 1u >= kRouletteDepth) {
            float survive = min(0.95f, max(throughput.x, max(throughput.y, throughput.z)));
            if (nextFloat(rng) >= survive)
                break;
            throughput /= survive;
        }
    }
    return radiance;
}

GLINT_SHADING_END

#endif
