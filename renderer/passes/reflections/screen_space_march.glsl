// Screen-space reflection: a ray marched through the depth pyramid (depth_pyramid.glsl), after
// the hierarchical-Z tracing of Uludag (GPU Pro 5, 2014). In screen space a ray is a line along
// which pixel position and 1 / depth vary linearly, so it is stepped from cell to cell: where
// it passes wholly in front of a cell's nearest depth, the cell holds nothing it can hit and
// the march climbs a level to take larger steps; where it reaches behind it, the march descends,
// advancing to where the ray crosses that depth. At the finest level a ray that spans the
// surface's depth within `thickness` (a share of the depth, for the depth's change across a
// pixel) hits it if the surface faces it. A ray that passes behind a surface, leaves the frame
// or uses up `steps` finds nothing: what it meets is unknown to screen space, and the ray
// tracer takes it.
#ifndef GLINT_PASSES_REFLECTIONS_SCREEN_SPACE_MARCH_GLSL
#define GLINT_PASSES_REFLECTIONS_SCREEN_SPACE_MARCH_GLSL

#include "passes/reflections/depth_pyramid.glsl"

// The continuous pixel position (centres at .5, as the raster sampled this frame) of a point
// in front of the camera.
vec2 pixelPositionOf(vec3 point) {
    return ndcToPixel(projectToNdc(frame.camera, point).xy, vec2(frameSize())) + frame.jitter.xy;
}

// The parameter along `delta` from `start` at which the ray leaves the cell `cell` of size
// `size` pixels.
float cellExit(vec2 start, vec2 delta, vec2 cell, float size) {
    vec2 boundary = (cell + step(vec2(0.0), delta)) * size;
    vec2 s = (boundary - start) / delta; // +-inf along an axis the ray does not move along
    s = mix(s, vec2(1e30), lessThanEqual(abs(delta), vec2(1e-9)));
    return min(s.x, s.y);
}

// The pixel the ray from `origin` along unit `direction` hits first, if screen space finds it.
bool marchScreenSpace(vec3 origin, vec3 direction, float thickness, int steps,
                      out ivec2 hitPixel) {
    hitPixel = ivec2(0);
    vec3 forward = vec3(frame.camera.forward);
    float originDepth = dot(origin - vec3(frame.camera.position), forward);
    float depthRate = dot(direction, forward);
    // The far end: far enough to cross the frame, clipped short of the near plane.
    float near = max(frame.camera.position.w, 1e-3);
    float length = 1e3 * originDepth;
    if (depthRate < 0.0)
        length = min(length, (near - originDepth) / depthRate * 0.99);
    vec3 end = origin + direction * length;
    vec2 start = pixelPositionOf(origin);
    vec2 delta = pixelPositionOf(end) - start;
    float k0 = 1.0 / originDepth;
    float k1 = 1.0 / dot(end - vec3(frame.camera.position), forward);
    vec2 size = vec2(frameSize());
    // Where the segment leaves the frame.
    vec2 exitX = (mix(vec2(0.0), size, step(vec2(0.0), delta)) - start) / delta;
    exitX = mix(exitX, vec2(1e30), lessThanEqual(abs(delta), vec2(1e-9)));
    float sEnd = min(1.0, min(exitX.x, exitX.y));
    // A ray along the view direction moves less than a pixel: screen space cannot follow it.
    if (max(abs(delta.x), abs(delta.y)) * sEnd < 1.0)
        return false;
    float nudge = 0.01 / max(abs(delta.x), abs(delta.y)); // a hundredth of a pixel
    float s = cellExit(start, delta, floor(start), 1.0) + nudge;
    int level = 0;
    for (int i = 0; i < steps && s < sEnd; ++i) {
        vec2 position = start + delta * s;
        float cellSize = float(1 << level);
        vec2 cell = floor(position / cellSize);
        float sOut = min(cellExit(start, delta, cell, cellSize), sEnd);
        float kIn = mix(k0, k1, s);
        float kOut = mix(k0, k1, sOut);
        float nearestOnRay = 1.0 / max(kIn, kOut);
        float farthestOnRay = 1.0 / min(kIn, kOut);
        float surface = pyramidDepth(level, ivec2(cell));
        if (farthestOnRay < surface) {
            // Wholly in front of everything in the cell.
            s = sOut + nudge;
            level = min(level + 1, kPyramidLevels);
        } else if (level > 0) {
            // Somewhere in the cell the ray reaches the nearest depth: go to where it does.
            if (kIn > 1.0 / surface)
                s = clamp((1.0 / surface - k0) / (k1 - k0), s, sOut);
            level--;
        } else if (nearestOnRay > surface * (1.0 + thickness)) {
            // Behind the surface: what the ray meets there, screen space does not know.
            return false;
        } else if (dot(imageLoad(normalDepth, ivec2(cell)).xyz, direction) < 0.0) {
            hitPixel = ivec2(cell);
            return true;
        } else {
            s = sOut + nudge; // a surface facing away (the one it leaves, in the next pixels)
        }
    }
    return false;
}

#endif
