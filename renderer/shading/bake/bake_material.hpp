#pragma once
// Layer bake-down: replaces a layer stack by a cheaper one (at most `maxLayers` layers: one
// dielectric coat over the full stack's base kind, or that base alone) whose parameters are
// fitted so that f |cos| matches the full stack's over a fixed set of directions
// (fit_directions.hpp) and, for materials with a roughness texture, over roughness scales.

#include "scene/scene.hpp"
#include "shading/bake/fit_directions.hpp"

#include <cstddef>

namespace glint::shading::bake {

struct BakeOptions {
    std::size_t maxLayers = 2; // >= 1
};

struct BakeResult {
    scene::Material material; // the baked material (emission, textures, name kept)
    std::size_t layersBefore = 0;
    std::size_t layersAfter = 0;
    // false: already at most maxLayers, or its clearcoat is textured; returned unchanged with
    // zero error
    bool fitted = false;
    FitError error;
};

// Throws InputError (naming the material) for a stack the material code cannot represent and
// for maxLayers == 0. Deterministic: the same input gives the same result on every run.
BakeResult bakeMaterial(const scene::Material& full, const BakeOptions& options);

} // namespace glint::shading::bake
