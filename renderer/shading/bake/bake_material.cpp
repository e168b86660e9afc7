#include "shading/bake/bake_material.hpp"

#include "core/error.hpp"
#include "shading/bake/coordinate_descent.hpp"
#include "shading/material_from_scene.hpp"

#include <functional>
#include <optional>

namespace glint::shading::bake {

namespace {

using scene::LayerKind;

// Roughness textures multiply every layer's roughness, so such materials are fitted at these
// scales too: the baked stack must stay close wherever the texture takes it.
constexpr std::array<float, 3> kTexturedRoughnessScales{1.0f, 0.6f, 0.3f};
constexpr float kMaxFittedIor = 3.0f;

// One fitted number of the cheap stack: where it lives and its range.
struct FitParameter {
    std::function<float&(scene::Material&)> value;
    Bounds1d bounds;
};

scene::Material withRoughnessScale(scene::Material material, float scale) {
    // As the shaders apply the texture: a clearcoat keeps its own roughness.
    for (std::size_t i = material.clearcoat ? 1 : 0; i < material.layers.size(); ++i)
        material.layers[i].roughness *= scale;
    return material;
}

// The starting point: the top coat's lobe, the coats' combined coverage, the full base.
scene::Material initialCheapStack(const scene::Material& full, bool withCoat) {
    scene::Material cheap = full;
    // The fitted coat stands for all the coats, roughened by the roughness texture as the fit
    // measured it: it is not a clearcoat of its own.
    cheap.clearcoat = false;
    const scene::MaterialLayer& base = full.layers.back();
    cheap.layers = {base};
    if (!withCoat)
        return cheap;
    scene::MaterialLayer coat = full.layers.front();
    float uncovered = 1.0f;
    for (std::size_t i = 0; i + 1 < full.layers.size(); ++i)
        uncovered *= 1.0f - full.layers[i].coverage;
    coat.coverage = 1.0f - uncovered;
    coat.absorption = glm::vec3(0.0f); // the base colour carries the tint
    coat.thickness = 0.0f;
    cheap.layers.insert(cheap.layers.begin(), coat);
    return cheap;
}

// Where the descent starts. Without a coat, the base's metal lobe is what can take over the
// coat's reflection, but from the base's own roughness the descent rarely finds a narrow coat
// lobe, so it also starts from the top coat's roughness.
std::vector<scene::Material> startingStacks(const scene::Material& full, bool withCoat) {
    std::vector<scene::Material> starts{initialCheapStack(full, withCoat)};
    if (!withCoat && full.layers.back().kind == LayerKind::Diffuse) {
        scene::Material coatLike = starts.front();
        coatLike.layers.front().roughness = full.layers.front().roughness;
        starts.push_back(coatLike);
    }
    return starts;
}

std::vector<FitParameter> fitParameters(const scene::Material& cheap) {
    std::vector<FitParameter> parameters;
    const std::size_t base = cheap.layers.size() - 1;
    const auto layer = [](std::size_t index) {
        return [index](scene::Material& m) -> scene::MaterialLayer& { return m.layers[index]; };
    };
    const auto colour = [&](std::size_t index, glm::vec3 scene::MaterialLayer::*field) {
        for (int channel = 0; channel < 3; ++channel)
            parameters.push_back(
                {[at = layer(index), field, channel](scene::Material& m) -> float& {
                     return (at(m).*field)[channel];
                 },
                 {}});
    };
    const auto scalar = [&](std::size_t index, float scene::MaterialLayer::*field,
                            Bounds1d bounds) {
        parameters.push_back(
            {[at = layer(index), field](scene::Material& m) -> float& { return at(m).*field; },
             bounds});
    };
    if (base == 1) {
        scalar(0, &scene::MaterialLayer::roughness, {});
        scalar(0, &scene::MaterialLayer::ior, {1.0f, kMaxFittedIor});
        scalar(0, &scene::MaterialLayer::coverage, {});
    }
    scalar(base, &scene::MaterialLayer::roughness, {});
    const scene::MaterialLayer& baseLayer = cheap.layers[base];
    if (baseLayer.kind == LayerKind::Diffuse) {
        colour(base, &scene::MaterialLayer::albedo);
        scalar(base, &scene::MaterialLayer::metalness, {});
    } else if (baseLayer.kind == LayerKind::Conductor && !baseLayer.complexIor) {
        colour(base, &scene::MaterialLayer::conductorF0);
    }
    return parameters;
}

// The full stack and its direction set at each roughness scale the fit covers.
struct FitTarget {
    std::vector<float> roughnessScales;
    std::vector<std::vector<DirectionPair>> directionSets;
};

FitTarget fitTarget(const scene::Material& full) {
    FitTarget target;
    if (full.textures.roughness >= 0)
        target.roughnessScales.assign(kTexturedRoughnessScales.begin(),
                                      kTexturedRoughnessScales.end());
    else
        target.roughnessScales = {1.0f};
    for (const float scale : target.roughnessScales)
        target.directionSets.push_back(
            fitDirections(toShadingMaterial(withRoughnessScale(full, scale))));
    return target;
}

FitError measure(const FitTarget& target, const scene::Material& cheap) {
    FitErrorSum sum;
    for (std::size_t i = 0; i < target.roughnessScales.size(); ++i)
        sum.add(target.directionSets[i],
                toShadingMaterial(withRoughnessScale(cheap, target.roughnessScales[i])));
    return sum.result();
}

// Fits the parameters of `cheap` in place.
void fitFrom(const FitTarget& target, scene::Material& cheap) {
    const std::vector<FitParameter> parameters = fitParameters(cheap);
    std::vector<float> start;
    std::vector<Bounds1d> bounds;
    for (const FitParameter& parameter : parameters) {
        start.push_back(parameter.value(cheap));
        bounds.push_back(parameter.bounds);
    }
    const auto apply = [&](const std::vector<float>& values) {
        for (std::size_t i = 0; i < parameters.size(); ++i)
            parameters[i].value(cheap) = values[i];
    };
    apply(minimiseCoordinateDescent(
        [&](const std::vector<float>& values) {
            apply(values);
            return double(measure(target, cheap).objective());
        },
        start, bounds));
}

} // namespace

BakeResult bakeMaterial(const scene::Material& full, const BakeOptions& options) {
    if (options.maxLayers == 0)
        throw InputError("material '" + full.name + "': cannot bake to 0 layers (at least 1)");
    toShadingMaterial(full); // rejects stacks the material code cannot represent
    BakeResult result{full, full.layers.size(), full.layers.size(), false, {}};
    // A fitted coat has one coverage and roughness; it cannot follow clearcoat textures.
    const bool texturedClearcoat =
        full.textures.clearcoat >= 0 || full.textures.clearcoatRoughness >= 0;
    if (full.layers.size() <= options.maxLayers || texturedClearcoat)
        return result;

    const FitTarget target = fitTarget(full);
    std::optional<FitError> bestError;
    for (scene::Material cheap : startingStacks(full, options.maxLayers >= 2)) {
        fitFrom(target, cheap);
        const FitError error = measure(target, cheap);
        if (bestError && !(error.objective() < bestError->objective()))
            continue;
        bestError = error;
        result.material = cheap;
    }
    result.layersAfter = result.material.layers.size();
    result.fitted = true;
    result.error = *bestError;
    return result;
}

} // namespace glint::shading::bake
