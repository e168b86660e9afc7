// The pinhole camera and the per-frame constants every hybrid pass reads. Pixel (x, y) of a
// W x H image looks along forward + u * right - v * up with u = (x + 0.5) / W * 2 - 1 and
// v = (y + 0.5) / H * 2 - 1 (y grows downwards), exactly as the path tracer's camera rays do.
#ifndef GLINT_SHADING_CAMERA_GLSL
#define GLINT_SHADING_CAMERA_GLSL

#include "shading/prelude.glsl"

GLINT_SHADING_BEGIN

struct PinholeCamera { // std430: 64 bytes
    vec4 position;     // w: near plane distance of the raster projection
    vec4 forward;      // unit
    vec4 right;        // scaled by tan(fov / 2) * aspect
    vec4 up;           // scaled by tan(fov / 2)
};

struct FrameConstants { // std430: 160 bytes
    PinholeCamera camera;
    PinholeCamera previousCamera;
    vec4 jitter; // xy: this frame's sub-pixel raster offset in pixels, zw: the previous frame's
    uvec4 frame; // x: frame index, y: seed, z: width, w: height
};

GLINT_FN vec3 cameraRayDirection(IN(PinholeCamera) c, IN(vec2) ndc) {
    return normalize(vec3(c.forward) + ndc.x * vec3(c.right) - ndc.y * vec3(c.up));
}

// Normalised device coordinates (x, y in [-1, 1] across the image) and view depth of a point.
GLINT_FN vec3 projectToNdc(IN(PinholeCamera) c, IN(vec3) p) {
    vec3 d = p - vec3(c.position);
    float depth = dot(d, vec3(c.forward));
    float x = dot(d, vec3(c.right)) / (dot(vec3(c.right), vec3(c.right)) * depth);
    float y = -dot(d, vec3(c.up)) / (dot(vec3(c.up), vec3(c.up)) * depth);
    return vec3(x, y, depth);
}

// Clip coordinates for the raster: linear in the point, so primitives behind the camera clip
// correctly; z / w = 1 - near / depth maps [near, infinity) to [0, 1).
GLINT_FN vec4 projectToClip(IN(PinholeCamera) c, IN(vec3) p) {
    vec3 d = p - vec3(c.position);
    float depth = dot(d, vec3(c.forward));
    float x = dot(d, vec3(c.right)) / dot(vec3(c.right), vec3(c.right));
    float y = -dot(d, vec3(c.up)) / dot(vec3(c.up), vec3(c.up));
    return vec4(x, y, depth - c.position.w, depth);
}

// Pixel coordinates (continuous, pixel centres at .5) of normalised device coordinates.
GLINT_FN vec2 ndcToPixel(IN(vec2) ndc, IN(vec2) size) { return (ndc * 0.5f + vec2(0.5f)) * size; }

GLINT_SHADING_END

#endif
