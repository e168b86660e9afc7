// The reflection ray of a ray pixel, drawn alike by the stage that marches it in screen space
// and the stage that traces it: the lobes of the traced pixel's whole layer stack
// (sampleSpecularReflection: a layer picked by its estimated reflection, GGX visible normals,
// the pdfs of all layers summed) with a Halton sequence over frames, Cranley-Patterson rotated
// per pixel. The includer declares the images `visibilityTarget` and `normalDepth`.
#ifndef GLINT_PASSES_REFLECTIONS_REFLECTION_RAY_GLSL
#define GLINT_PASSES_REFLECTIONS_REFLECTION_RAY_GLSL

#include "passes/gbuffer/gbuffer.glsl"
#include "passes/reflections/reconstruction_pattern.glsl"
#include "passes/reflections/reflections.glsl"
#include "shading/lights.glsl"

struct ReflectionRay {
    ivec2 pixel;     // the full-resolution pixel it leaves from
    uint pixelIndex; // its index in the frame, for random streams
    float depth;     // its G-buffer depth (0: sky)
    uint sampleIndex; // of the pixel's reflection rays so far
    Surface surface;
    Ray ray;
    float pdf;
};

// Whether the material's specular lobes are all at most `maxAlpha` wide (GGX alpha, before
// textures, which only scale roughness down): a sharp reflector, whose pixels at half
// resolution trace their own ray every frame (reflections.sharp).
bool sharpReflector(uvec4 visibility, float maxAlpha) {
    uint material = uint(sceneTriangle(visibility.x - 1u).info.x + 0.5);
    return sceneMaterialWidestAlpha(material) <= maxAlpha;
}

// The ray of full-resolution pixel `pixel`, sample `sampleIndex` of its sequence.
bool reflectionRayAt(ivec2 pixel, uint sampleIndex, float sampleBias, out ReflectionRay r) {
    r.pixel = pixel;
    r.depth = 0.0;
    if (outsideFrame(r.pixel))
        return false;
    uvec4 visibility = imageLoad(visibilityTarget, r.pixel);
    r.depth = imageLoad(normalDepth, r.pixel).w;
    if (gbufferIsSky(visibility))
        return false;
    r.surface = gbufferSurface(visibility, r.pixel);
    vec3 woLocal = surfaceToLocal(r.surface, -gbufferViewDirection(r.pixel));
    r.pixelIndex = reflectionPixelIndex(r.pixel);
    r.sampleIndex = sampleIndex;
    vec3 u = reflectionSample(r.pixelIndex, r.sampleIndex, frame.frame.y);
    // Truncating the lobe's tail: the visible normal's radius stays below sqrt(1 - bias).
    u.y *= 1.0 - sampleBias;
    BsdfSample b = sampleSpecularReflection(r.surface.material, woLocal, u);
    if (!b.valid)
        return false;
    vec3 direction = normalize(surfaceToWorld(r.surface, b.wi));
    r.ray.origin = surfaceSpawnOrigin(r.surface, direction);
    r.ray.tMin = 0.0;
    r.ray.direction = direction;
    r.ray.tMax = kDistantLight;
    r.pdf = b.pdf;
    return true;
}

// Which pixel's ray layer `layer` of a ray pixel holds this frame, and its sample index: ray
// `layer` of `rpp` of the quad's traced pixel, or, in layers past `rpp` (reflections.sharp), the
// ray of the pixel whose turn comes `layer` frames later, where it is a sharp reflector (false
// where it is not: its layer holds nothing). One choice, so that a vector of invocations draws
// its rays by one inlined reflectionRayAt whatever its layers.
bool reflectionRayPixel(ivec2 rayPixel, uint layer, uint rpp, int stride, float maxAlpha,
                        out ivec2 pixel, out uint sampleIndex) {
    if (layer < rpp) {
        pixel = tracedPixel(rayPixel, frame.frame.x, stride);
        sampleIndex = reflectionSampleIndex(layer, rpp, stride);
        return true;
    }
    // A sharp reflector's pixel traces every frame, so its count of rays is the frame index.
    pixel = sharpRayPixel(rayPixel, frame.frame.x, layer);
    sampleIndex = frame.frame.x;
    return !outsideFrame(pixel) && !gbufferIsSky(imageLoad(visibilityTarget, pixel)) &&
           sharpReflector(imageLoad(visibilityTarget, pixel), maxAlpha);
}

#endif
