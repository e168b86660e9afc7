// Alpha (glTF's alphaMode MASK and BLEND): whether a world triangle's surface is there at a
// point, the one test of the raster passes, the GPU traversal and Embree's filter, so that every
// ray and every pixel agree on the holes. A blended surface is there for a fraction alpha of
// the rays, each deciding by its own uniform number (stochastic transparency), so that on
// average it lets 1 - alpha through. The includer provides GLINT_TRIANGLE(i),
// GLINT_MATERIAL_TEXTURES(i) and texture.glsl's accessors.
#ifndef GLINT_SHADING_ALPHA_MASK_GLSL
#define GLINT_SHADING_ALPHA_MASK_GLSL

#include "shading/ray.glsl"
#include "shading/sampling.glsl"
#include "shading/scene_features.glsl"
#include "shading/texture.glsl"

GLINT_SHADING_BEGIN

// `barycentrics`: the weights of corners 1 and 2; `blendSample`: uniform in [0, 1), the draw
// of this ray or pixel for a blended surface.
GLINT_FN bool surfacePresent(GLINT_SCENE_PARAMS uint worldTriangle, IN(vec2) barycentrics,
                             float blendSample) {
    if (!sceneUses(kUsesAlpha))
        return true;
    TriangleData t = GLINT_TRIANGLE(worldTriangle);
    MaterialTextures m = GLINT_MATERIAL_TEXTURES(uint(t.info.x));
    if (m.options.z == 0.0f)
        return true;
    float alpha = m.options.w;
    if (sceneUses(kUsesBaseColorTexture) && m.textures.x >= 0)
        alpha *= sampleTexture(GLINT_SCENE_ARGS m.textures.x, triangleTexcoord(t, barycentrics)).w;
    return m.options.z < 0.0f ? blendSample < alpha : alpha >= m.options.z;
}

GLINT_FN float unitFromHash(uint h) { return float(h >> 8u) * (1.0f / 16777216.0f); }

// A ray's draw for a triangle: a hash of both, the same in every tracer, new for every ray.
GLINT_FN float rayBlendSample(IN(Ray) ray, uint worldTriangle) {
    uint h = pcgHash(worldTriangle);
    h = pcgHash(h ^ floatBitsToUint(ray.origin.x));
    h = pcgHash(h ^ floatBitsToUint(ray.origin.y));
    h = pcgHash(h ^ floatBitsToUint(ray.origin.z));
    h = pcgHash(h ^ floatBitsToUint(ray.direction.x));
    h = pcgHash(h ^ floatBitsToUint(ray.direction.y));
    return unitFromHash(pcgHash(h ^ floatBitsToUint(ray.direction.z)));
}

// A raster pixel's draw for a triangle in one frame (the temporal passes average the frames).
GLINT_FN float pixelBlendSample(IN(uvec2) pixel, uint frame, uint worldTriangle) {
    uint h = pcgHash(pcgHash(worldTriangle) ^ pixel.x);
    return unitFromHash(pcgHash(h ^ (pixel.y + (frame << 16u))));
}

GLINT_SHADING_END

#endif
