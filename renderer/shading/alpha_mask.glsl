// Alpha masks (glTF's alphaMode MASK): whether a world triangle's surface is there at a point,
// the one test of the raster passes, the GPU traversal and Embree's filter, so that every ray
// and every pixel agree on the holes. The includer provides GLINT_TRIANGLE(i),
// GLINT_MATERIAL_TEXTURES(i) and texture.glsl's accessors.
#ifndef GLINT_SHADING_ALPHA_MASK_GLSL
#define GLINT_SHADING_ALPHA_MASK_GLSL

#include "shading/texture.glsl"

GLINT_SHADING_BEGIN

// `barycentrics`: the weights of corners 1 and 2.
GLINT_FN bool surfacePresent(GLINT_SCENE_PARAMS uint worldTriangle, IN(vec2) barycentrics) {
    TriangleData t = GLINT_TRIANGLE(worldTriangle);
    MaterialTextures m = GLINT_MATERIAL_TEXTURES(uint(t.info.x));
    if (m.options.z <= 0.0f)
        return true;
    float alpha = m.options.w;
    if (m.textures.x >= 0) {
        float w = 1.0f - barycentrics.x - barycentrics.y;
        vec2 uv = w * vec2(t.position0.w, t.normal0.w) +
                  barycentrics.x * vec2(t.position1.w, t.normal1.w) +
                  barycentrics.y * vec2(t.position2.w, t.normal2.w);
        alpha *= sampleTexture(GLINT_SCENE_ARGS m.textures.x, uv).w;
    }
    return alpha >= m.options.z;
}

GLINT_SHADING_END

#endif
