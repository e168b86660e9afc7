// Display transform: exposure, a filmic curve, then the sRGB transfer function. The curve is
// Narkowicz's fit of the ACES reference rendering transform, x(2.51x + 0.03) / (x(2.43x + 0.59)
// + 0.14) per channel, applied to 0.6x the exposed radiance (the fit's own input scale): it
// compresses highlights smoothly to 1 instead of clipping and darkens and saturates mid-tones
// slightly, like film. The GPU tonemap pass and the CPU preview writer both use it.
#ifndef GLINT_SHADING_TONEMAP_GLSL
#define GLINT_SHADING_TONEMAP_GLSL

#include "shading/color.glsl"

GLINT_SHADING_BEGIN

GLINT_FN float filmicCurve(float x) {
    x *= 0.6f;
    return clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}

// Linear HDR radiance to display-encoded sRGB in [0, 1]; `exposure` in stops.
GLINT_FN vec3 tonemapToDisplay(IN(vec3) radiance, float exposure) {
    vec3 exposed = max(radiance, vec3(0.0f)) * exp2(exposure);
    return srgbEncode(vec3(filmicCurve(exposed.x), filmicCurve(exposed.y), filmicCurve(exposed.z)));
}

GLINT_SHADING_END

#endif
