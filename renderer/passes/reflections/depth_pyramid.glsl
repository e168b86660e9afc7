// The nearest-depth pyramid of the screen-space march, in one R32F image. Level 0 is the
// G-buffer's depth; the frame is padded to a multiple of 2^kPyramidLevels so that level L is
// exactly (padded size) / 2^L and a texel at level L covers the 2^L x 2^L pixels below it.
// Level 1 lies at the image's origin, levels 2 and up one above the other in the column to its
// right: level L (>= 2) at (W/2, H/2 - H/2^(L-1)) for the padded W x H. The includer declares
// the images `normalDepth` and `depthPyramid`.
#ifndef GLINT_PASSES_REFLECTIONS_DEPTH_PYRAMID_GLSL
#define GLINT_PASSES_REFLECTIONS_DEPTH_PYRAMID_GLSL

// Levels above the G-buffer (set by the pass: the coarsest cells are 2^kPyramidLevels pixels).
layout(constant_id = 0) const int kPyramidLevels = 7;
// The depth of the sky and of what lies outside the frame: farther than any surface.
const float kFarDepth = 1.0e30;

ivec2 paddedFrameSize() {
    const int cell = 1 << kPyramidLevels;
    return (frameSize() + cell - 1) / cell * cell;
}

ivec2 pyramidLevelSize(int level) { return paddedFrameSize() >> level; }

// Where texel `texel` of level `level` (>= 1) lies in the pyramid image.
ivec2 pyramidTexel(int level, ivec2 texel) {
    ivec2 padded = paddedFrameSize();
    if (level == 1)
        return texel;
    return texel + ivec2(padded.x >> 1, (padded.y >> 1) - (padded.y >> (level - 1)));
}

// The nearest view depth over texel `texel` of level `level`.
float pyramidDepth(int level, ivec2 texel) {
    if (level == 0) {
        if (any(greaterThanEqual(texel, frameSize())) || any(lessThan(texel, ivec2(0))))
            return kFarDepth;
        float depth = imageLoad(normalDepth, texel).w;
        return depth > 0.0 ? depth : kFarDepth;
    }
    return imageLoad(depthPyramid, pyramidTexel(level, texel)).x;
}

#endif
