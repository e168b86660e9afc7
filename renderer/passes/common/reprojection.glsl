// Reprojection of a temporal pass's history, and clipping it to the current neighbourhood. The
// includer declares the images `history` (.w > 0 where it holds a value) and `previousNormalDepth`
// (the G-buffer's normals and depth of the previous frame).
#ifndef GLINT_PASSES_COMMON_REPROJECTION_GLSL
#define GLINT_PASSES_COMMON_REPROJECTION_GLSL

// History at a continuous pixel position from the bilinear taps that see the same surface.
bool reprojectHistory(vec2 position, vec3 normal, float expectedDepth, out vec4 value) {
    vec2 base = floor(position - 0.5);
    vec2 f = position - 0.5 - base;
    value = vec4(0.0);
    float weightSum = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 offset = ivec2(i & 1, i >> 1);
        ivec2 tap = ivec2(base) + offset;
        if (any(lessThan(tap, ivec2(0))) || any(greaterThanEqual(tap, frameSize())))
            continue;
        vec4 previous = imageLoad(previousNormalDepth, tap);
        bool sameSurface = previous.w > 0.0 &&
                           abs(previous.w - expectedDepth) < 0.05 * expectedDepth &&
                           dot(previous.xyz, normal) > 0.9;
        vec4 h = imageLoad(history, tap);
        if (!sameSurface || h.w <= 0.0)
            continue;
        float w = (offset.x == 1 ? f.x : 1.0 - f.x) * (offset.y == 1 ? f.y : 1.0 - f.y);
        value += w * h;
        weightSum += w;
    }
    if (weightSum < 1e-3)
        return false;
    value /= weightSum;
    return true;
}

// Moves `value` along the line to the box centre until it lies inside the box.
vec3 clipToBox(vec3 value, vec3 centre, vec3 halfSize) {
    vec3 offset = value - centre;
    vec3 units = abs(offset / max(halfSize, vec3(1e-6)));
    float largest = max(units.x, max(units.y, units.z));
    return largest > 1.0 ? centre + offset / largest : value;
}

#endif
