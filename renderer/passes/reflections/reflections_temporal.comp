#version 460
#extension GL_GOOGLE_include_directive : require
// Temporal accumulation of the reconstructed reflections. Two reprojections of last frame's
// result: by the surface (its motion vector; depth and normal must match) and by the reflected
// hit (the point seen in the reflection lies `hit distance` beyond the surface along the view
// ray, and moves with parallax of its own: on a mirror the surface's motion vector smears the
// reflection). The one closer to this frame's 5x5 neighbourhood is taken, clipped to that
// neighbourhood's box (mean +- gamma deviations) against stale colour, and blended in with
// weight max(alpha, 1 / frames accumulated). The reconstruction's variance is smoothed with
// hysteresis 0.5 along the same reprojection (.x), and divided by the frames accumulated for
// the variance of the accumulated mean (.y), which the cleanup reads: a converged reflection
// is not blurred for the noise of its single frames. Where a sharp lobe's own ray ends far
// from where its last one did, the reflected object changed, and the quad's history restarts
// (reflectedObjectChanged).

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/reflections/reconstruction_pattern.glsl"
#include "passes/reflections/reflections.glsl"
#include "pipeline/frame_bindings.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform readonly image2D reconstructed;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D hitDistance;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform readonly image2D previousNormalDepth;
layout(binding = GLINT_PASS_BINDING + 4, rgba32f) uniform readonly image2D motion;
layout(binding = GLINT_PASS_BINDING + 5, rgba32f) uniform readonly image2D history;
layout(binding = GLINT_PASS_BINDING + 6, rgba32f) uniform writeonly image2D accumulated;
layout(binding = GLINT_PASS_BINDING + 7, rgba32f) uniform readonly image2D previousVariance;
layout(binding = GLINT_PASS_BINDING + 8, rgba32f) uniform writeonly image2D variance;

layout(push_constant) uniform Parameters {
    float alpha;
    float gamma;
    uint historyValid;
    float distanceReset; // relative change of a sharp lobe's hit distance that restarts it (0: off)
    int stride;          // 2: one ray per 2x2 quad
} parameters;

#include "passes/common/reprojection.glsl"

// A sharp lobe (footprint at most this many pixels) reflects what its hit distance says.
const float kSharpFootprint = 2.0;

// Whether another object moved into the reflection of `pixel`'s quad or out of it: its traced
// pixel's own ray this frame (hitDistance .z, a sharp lobe's, nearly the same direction each
// time it is traced) ended more than `distanceReset` of the farther distance away from where
// every last own ray around it ended (variance .w, carried along the surface). Around it: a
// ray that grazes an edge of the reflection lands on either side of it from one time to the
// next, and one of its neighbours saw that side last. Each quad traces a pixel every frame, so
// a change shows the frame it happens.
bool reflectedObjectChanged(ivec2 pixel, int stride) {
    if (parameters.distanceReset <= 0.0 || parameters.historyValid == 0u)
        return false;
    ivec2 traced = tracedPixel(pixel / stride, frame.frame.x, stride);
    if (outsideFrame(traced))
        return false;
    vec4 hit = imageLoad(hitDistance, traced);
    if (hit.z <= 0.0 || hit.y > kSharpFootprint)
        return false;
    ivec2 centre = ivec2(floor(vec2(traced) + vec2(0.5) + imageLoad(motion, traced).xy));
    bool known = false;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 tap = centre + ivec2(dx, dy);
            if (any(lessThan(tap, ivec2(0))) || any(greaterThanEqual(tap, frameSize())))
                continue;
            float before = imageLoad(previousVariance, tap).w;
            if (before <= 0.0)
                continue;
            if (abs(hit.z - before) <= parameters.distanceReset * max(hit.z, before))
                return false;
            known = true;
        }
    return known;
}

// History at `position` from the bilinear taps whose surface faces like this one: the parallax
// tap lands where the reflected point was seen, on the same reflector but at another depth.
bool reprojectAlongReflector(vec2 position, vec3 normal, out vec4 value) {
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
        vec4 h = imageLoad(history, tap);
        if (previous.w <= 0.0 || dot(previous.xyz, normal) < 0.95 || h.w <= 0.0)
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

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    vec4 current = imageLoad(reconstructed, pixel);
    vec4 surface = imageLoad(normalDepth, pixel);
    if (surface.w <= 0.0) {
        imageStore(accumulated, pixel, vec4(0.0));
        imageStore(variance, pixel, vec4(0.0));
        return;
    }
    // The box spans 5x5 pixels: at half resolution each pixel's value comes from the rays of the
    // few quads around it, and a bright detail that none of a 3x3 box's rays met this frame
    // (a mirror's sharp reflection, seen by one ray in four frames) clipped the history dark.
    vec3 m1 = vec3(0.0);
    vec3 m2 = vec3(0.0);
    const int reach = 2;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            vec3 c =
                imageLoad(reconstructed, clamp(pixel + ivec2(dx, dy), ivec2(0), frameSize() - 1))
                    .rgb;
            m1 += c;
            m2 += c * c;
        }
    const float taps = float((2 * reach + 1) * (2 * reach + 1));
    vec3 mean = m1 / taps;
    vec3 deviation = sqrt(max(m2 / taps - mean * mean, vec3(0.0)));

    vec4 m = imageLoad(motion, pixel);
    vec2 surfacePosition = vec2(pixel) + vec2(0.5) + m.xy;
    vec4 bySurface;
    vec4 byHit;
    bool surfaceFound = parameters.historyValid != 0u &&
                        reprojectHistory(surfacePosition, surface.xyz, m.z, bySurface);
    bool hitFound = false;
    vec2 hitPosition = surfacePosition;
    vec4 hit = imageLoad(hitDistance, pixel);
    float distance = hit.x;
    if (parameters.historyValid != 0u && distance > 0.0) {
        vec3 position = positionAtDepth(pixel, surface.w);
        vec3 view = normalize(position - vec3(frame.camera.position));
        vec3 reflected = position + view * distance;
        // The reflected point's motion relative to the surface's, in last frame's image.
        vec2 size = vec2(frameSize());
        vec2 shift = ndcToPixel(projectToNdc(frame.previousCamera, reflected).xy, size) -
                     ndcToPixel(projectToNdc(frame.previousCamera, position).xy, size);
        hitPosition = surfacePosition + shift;
        hitFound = reprojectAlongReflector(hitPosition, surface.xyz, byHit);
    }
    vec4 previous = vec4(0.0);
    vec2 previousPosition = surfacePosition;
    bool found = surfaceFound || hitFound;
    if (surfaceFound && hitFound) {
        bool hitCloser = length((byHit.rgb - mean) / (deviation + 1e-4)) <
                         length((bySurface.rgb - mean) / (deviation + 1e-4));
        previous = hitCloser ? byHit : bySurface;
        previousPosition = hitCloser ? hitPosition : surfacePosition;
    } else if (found) {
        previous = surfaceFound ? bySurface : byHit;
        previousPosition = surfaceFound ? surfacePosition : hitPosition;
    }
    vec4 result = vec4(current.rgb, 1.0);
    float smoothedVariance = current.w;
    float frames = 1.0;
    vec4 previousStatistics = vec4(0.0);
    // The distance of this pixel's own ray: this frame's where it traced, else the last one.
    float ownDistance = hit.z;
    if (found) {
        ivec2 tap = clamp(ivec2(previousPosition), ivec2(0), frameSize() - 1);
        previousStatistics = imageLoad(previousVariance, tap);
        // Per pixel, so carried along the surface, restart or not.
        if (ownDistance <= 0.0 && surfaceFound)
            ownDistance = imageLoad(previousVariance,
                                    clamp(ivec2(surfacePosition), ivec2(0), frameSize() - 1))
                              .w;
        if (!reflectedObjectChanged(pixel, parameters.stride)) {
            vec3 clipped = clipToBox(previous.rgb, mean, parameters.gamma * deviation);
            frames = min(previous.w + 1.0, 1.0 / parameters.alpha);
            result = vec4(mix(clipped, current.rgb, max(parameters.alpha, 1.0 / frames)), frames);
            smoothedVariance = mix(previousStatistics.x, current.w, 0.5);
        }
    }
    imageStore(accumulated, pixel, result);
    imageStore(variance, pixel,
               vec4(smoothedVariance, smoothedVariance / frames, 0.0, ownDistance));
}
