#include "gpu_test_fixture.hpp"
#include "passes/test_triangle/test_triangle_pass.hpp"
#include "pipeline/frame_loop.hpp"

#include <array>

namespace {

// Signed area test of a pixel centre against the triangle's edges, in pixels.
double edge(const std::array<double, 2>& a, const std::array<double, 2>& b, double x, double y) {
    return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
}

} // namespace

TEST_F(GpuTest, RasterisedTriangleCoversExactlyThePixelCentresInsideIt) {
    const std::uint32_t width = 97, height = 61; // odd sizes catch off-by-one viewport errors
    glint::Settings settings = glint::defaultSettings();
    glint::FrameLoop loop(gpu(), {width, height}, settings);
    loop.run({.frames = 1});
    const glint::image::Image image = loop.readHdrImage();

    std::array<std::array<double, 2>, 3> screen;
    for (int i = 0; i < 3; ++i)
        screen[i] = {(glint::test_triangle::kTestTriangle.vertices[i][0] + 1.0) * 0.5 * width,
                     (glint::test_triangle::kTestTriangle.vertices[i][1] + 1.0) * 0.5 * height};
    const double twiceArea = edge(screen[0], screen[1], screen[2][0], screen[2][1]);
    int inside = 0, covered = 0, mismatches = 0;
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x) {
            const double cx = x + 0.5, cy = y + 0.5;
            double minimumDistance = 1e9;
            bool in = true;
            for (int e = 0; e < 3; ++e) {
                const auto& a = screen[e];
                const auto& b = screen[(e + 1) % 3];
                const double signedDistance = edge(a, b, cx, cy) /
                                              std::hypot(b[0] - a[0], b[1] - a[1]) *
                                              (twiceArea > 0 ? 1.0 : -1.0);
                in = in && signedDistance > 0;
                minimumDistance = std::min(minimumDistance, std::abs(signedDistance));
            }
            bool isTriangle = true;
            for (int c = 0; c < 3; ++c)
                isTriangle = isTriangle &&
                             image.at(x, y, c) == glint::test_triangle::kTestTriangle.radiance[c];
            covered += isTriangle;
            if (minimumDistance < 1e-3)
                continue; // on an edge: the tie-breaking rule decides, not geometry
            inside += in;
            mismatches += in != isTriangle;
        }
    EXPECT_EQ(mismatches, 0);
    EXPECT_GT(inside, 1000) << "the triangle covers a good part of the image";
    EXPECT_NEAR(covered, std::abs(twiceArea) / 2.0, 0.05 * std::abs(twiceArea) / 2.0);
}
