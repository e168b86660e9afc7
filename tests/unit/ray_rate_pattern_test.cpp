// The pixels that trace below one ray per pixel (passes/common/ray_rate_pattern.glsl): the
// ordered-dither matrix and its inverse, and the traced pixels' enumeration, which a trace's
// dispatch covers, against the pattern itself.
#include "passes/common/ray_rate_pattern.glsl"

#include <gtest/gtest.h>
#include <set>
#include <utility>

using namespace glint::shading;

TEST(RayRatePattern, RanksAreTheBayerMatrixAndPositionsInvertThem) {
    const unsigned bayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const unsigned rank = ditherRank(glm::ivec2(x, y));
            EXPECT_EQ(rank, bayer[y % 4][x % 4]) << x << ", " << y;
            EXPECT_EQ(ditherPosition(rank), glm::ivec2(x % 4, y % 4));
        }
}

TEST(RayRatePattern, TheEnumerationHoldsEachTracedPixelOnceAndEveryPixelTracesOncePerPeriod) {
    const glm::ivec2 size(13, 10); // the last tiles stick out of the frame
    const glm::ivec2 tiles = rateTiles(size);
    ASSERT_EQ(tiles, glm::ivec2(4, 3));
    for (const unsigned period : {1u, 2u, 4u, 8u, 16u}) {
        std::multiset<std::pair<int, int>> overPeriod;
        for (unsigned frame = 5; frame < 5 + period; ++frame) {
            std::set<std::pair<int, int>> enumerated;
            const unsigned count = tracedInvocations(tiles, period);
            EXPECT_EQ(count, 12u * 16u / period);
            for (unsigned index = 0; index < count; ++index) {
                glm::ivec2 pixel;
                ASSERT_TRUE(tracedPixelOfInvocation(index, frame, period, tiles, pixel));
                ASSERT_TRUE(tracesThisFrame(pixel, frame, period));
                EXPECT_TRUE(enumerated.insert({pixel.x, pixel.y}).second) << "twice: " << index;
            }
            glm::ivec2 past;
            EXPECT_FALSE(tracedPixelOfInvocation(count, frame, period, tiles, past));
            for (int y = 0; y < size.y; ++y)
                for (int x = 0; x < size.x; ++x) {
                    const bool traces = tracesThisFrame(glm::ivec2(x, y), frame, period);
                    EXPECT_EQ(enumerated.count({x, y}), traces ? 1u : 0u) << x << ", " << y;
                    if (traces)
                        overPeriod.insert({x, y});
                }
        }
        for (int y = 0; y < size.y; ++y)
            for (int x = 0; x < size.x; ++x)
                EXPECT_EQ(overPeriod.count({x, y}), 1u) << period << ": " << x << ", " << y;
    }
}

TEST(RayRatePattern, NeighbouringInvocationsTraceTheSameTile) {
    // Invocations run side by side in vectors of eight: at half rate one vector is one tile's
    // eight traced pixels, which lie within it.
    const glm::ivec2 tiles(10, 10);
    for (unsigned index = 0; index < tracedInvocations(tiles, 2); ++index) {
        glm::ivec2 first, pixel;
        tracedPixelOfInvocation(index / 8 * 8, 3, 2, tiles, first);
        tracedPixelOfInvocation(index, 3, 2, tiles, pixel);
        EXPECT_EQ(pixel / 4, first / 4) << index;
    }
}
