// Which pixels trace at a rate below one ray per pixel (ray_rate.hpp): `period` 1, 2, 4, 8 or
// 16 pixels share a ray, chosen by a 4x4 ordered-dither (Bayer) matrix whose values modulo the
// period rotate through the frames, so each pixel traces once every `period` frames and, within
// each frame, the traced pixels are spread evenly. A trace's dispatch covers this frame's traced
// pixels alone (tracedPixelOfInvocation): a CPU device (lavapipe) runs the whole shader for an
// invocation that returns early, its lanes masked, so skipping untraced pixels inside a
// dispatch over the frame saves little (shadows at 1/16 rays per pixel cost 8.4 ms on `shiny`
// at 320x180 that way, against 13.4 at 1; 1.8 with the dispatch over the traced pixels). GLSL
// and C++ (tested in tests/unit/ray_rate_pattern_test.cpp).
#ifndef GLINT_PASSES_COMMON_RAY_RATE_PATTERN_GLSL
#define GLINT_PASSES_COMMON_RAY_RATE_PATTERN_GLSL

#include "shading/prelude.glsl"

GLINT_SHADING_BEGIN

const uint kRateTileSize = 4u; // the matrix's side
const uint kRateTilePixels = 16u;

// The pixel's value in the 4x4 Bayer matrix (0 8 2 10 / 12 4 14 6 / 3 11 1 9 / 15 7 13 5): the
// 2x2 matrix (0 2 / 3 1) of the position in the 2x2 cell, times four, plus that of the cell.
GLINT_FN uint ditherRank(IN(ivec2) pixel) {
    uint x = uint(pixel.x);
    uint y = uint(pixel.y);
    uint inCell = 2u * ((x ^ y) & 1u) + (y & 1u);
    uint cell = 2u * (((x ^ y) >> 1u) & 1u) + ((y >> 1u) & 1u);
    return 4u * inCell + cell;
}

// The position in its tile of the pixel whose value is `rank`: ditherRank's inverse.
GLINT_FN ivec2 ditherPosition(uint rank) {
    uint inCell = rank >> 2u;
    uint cell = rank & 3u;
    uint y0 = inCell & 1u;
    uint y1 = cell & 1u;
    uint x0 = (inCell >> 1u) ^ y0;
    uint x1 = (cell >> 1u) ^ y1;
    return ivec2(int(x0 + 2u * x1), int(y0 + 2u * y1));
}

// Whether `pixel` traces in frame `frame`.
GLINT_FN bool tracesThisFrame(IN(ivec2) pixel, uint frame, uint period) {
    return ditherRank(pixel) % period == frame % period;
}

// Invocations of a dispatch over the pixels of `tiles` 4x4 tiles that trace in one frame.
GLINT_FN uint tracedInvocations(IN(ivec2) tiles, uint period) {
    return uint(tiles.x * tiles.y) * (kRateTilePixels / period);
}

// The pixel of invocation `index` of that dispatch in frame `frame`: the tiles' traced pixels,
// tile by tile (neighbouring invocations, which run side by side, trace neighbouring pixels).
// False past the last; `pixel` may lie outside a frame that does not fill its last tiles.
GLINT_FN bool tracedPixelOfInvocation(uint index, uint frame, uint period, IN(ivec2) tiles,
                                      OUT(ivec2) pixel) {
    uint perTile = kRateTilePixels / period;
    uint tile = index / perTile;
    uint rank = frame % period + (index % perTile) * period;
    ivec2 tileOrigin = ivec2(int(tile % uint(tiles.x)), int(tile / uint(tiles.x)));
    pixel = int(kRateTileSize) * tileOrigin + ditherPosition(rank);
    return index < tracedInvocations(tiles, period);
}

// The 4x4 tiles that cover a frame of `size` pixels.
GLINT_FN ivec2 rateTiles(IN(ivec2) size) {
    return (size + int(kRateTileSize) - 1) / int(kRateTileSize);
}

GLINT_SHADING_END

#endif
