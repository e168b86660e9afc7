#pragma once
// Test triangle: a graphics pass that rasterises one flat-coloured triangle over the HDR target.
// It exercises the raster path (pipeline, dynamic rendering, attachments) end to end until the
// G-buffer pass exists, and its known geometry lets tests check rasterised coverage.

#include "pipeline/pass.hpp"

#include <array>

namespace glint::test_triangle {

struct TestTriangle {
    // Vertices in normalised device coordinates (x right, y down), counter-clockwise on screen.
    std::array<std::array<float, 2>, 3> vertices;
    std::array<float, 3> radiance;
};

inline constexpr TestTriangle kTestTriangle{{{{-0.6f, 0.55f}, {0.7f, 0.4f}, {-0.05f, -0.65f}}},
                                            {4.0f, 1.5f, 0.5f}};

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::test_triangle
