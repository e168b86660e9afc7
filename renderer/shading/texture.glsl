// Bilinear texture lookup with wrapping; v = 0 is the top row (glTF convention). Texels are
// RGBA in one array; the includer provides GLINT_TEXTURE_INFO(index) -> TextureInfo and
// GLINT_TEXEL(i) -> vec4, and GLINT_SCENE_PARAMS.
#ifndef GLINT_SHADING_TEXTURE_GLSL
#define GLINT_SHADING_TEXTURE_GLSL

#include "shading/scene_layout.glsl"

GLINT_SHADING_BEGIN

// Wraps x in [-1, width] and y in [-1, height], the reach of sampleTexture's bilinear footprint,
// by one add or subtract: an integer modulo by a run-time value costs a SIMD CPU device
// (lavapipe) a scalar division per lane. The clamp keeps any other value inside the texture.
GLINT_FN int wrapTexel(int i, int size) {
    int wrapped = i < 0 ? i + size : (i >= size ? i - size : i);
    return clamp(wrapped, 0, size - 1);
}

GLINT_FN vec4 fetchTexel(GLINT_SCENE_PARAMS IN(TextureInfo) info, int x, int y) {
    int width = int(info.placement.y);
    int height = int(info.placement.z);
    x = wrapTexel(x, width);
    y = wrapTexel(y, height);
    return GLINT_TEXEL(info.placement.x + uint(y * width + x));
}

// Texture coordinates at barycentrics (weights of corners 1 and 2) of a triangle.
GLINT_FN vec2 triangleTexcoord(IN(TriangleData) t, IN(vec2) barycentrics) {
    float w = 1.0f - barycentrics.x - barycentrics.y;
    return w * vec2(t.position0.w, t.normal0.w) +
           barycentrics.x * vec2(t.position1.w, t.normal1.w) +
           barycentrics.y * vec2(t.position2.w, t.normal2.w);
}

GLINT_FN vec4 sampleTexture(GLINT_SCENE_PARAMS int texture, IN(vec2) uv) {
    TextureInfo info = GLINT_TEXTURE_INFO(texture);
    float x = (uv.x - floor(uv.x)) * float(info.placement.y) - 0.5f;
    float y = (uv.y - floor(uv.y)) * float(info.placement.z) - 0.5f;
    int x0 = int(floor(x));
    int y0 = int(floor(y));
    float fx = x - float(x0);
    float fy = y - float(y0);
    vec4 top = mix(fetchTexel(GLINT_SCENE_ARGS info, x0, y0),
                   fetchTexel(GLINT_SCENE_ARGS info, x0 + 1, y0), fx);
    vec4 bottom = mix(fetchTexel(GLINT_SCENE_ARGS info, x0, y0 + 1),
                      fetchTexel(GLINT_SCENE_ARGS info, x0 + 1, y0 + 1), fx);
    return mix(top, bottom, fy);
}

GLINT_SHADING_END

#endif
