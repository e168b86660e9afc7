#include "shading/material_from_scene.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <string>

namespace glint::shading {

namespace {

float kindCode(scene::LayerKind kind) {
    switch (kind) {
    case scene::LayerKind::DielectricCoat:
        return float(kLayerDielectricCoat);
    case scene::LayerKind::Conductor:
        return float(kLayerConductor);
    case scene::LayerKind::Diffuse:
        return float(kLayerDiffuse);
    case scene::LayerKind::Dielectric:
        return float(kLayerDielectric);
    }
    return float(kLayerDiffuse);
}

MaterialLayer toShadingLayer(const scene::MaterialLayer& layer) {
    MaterialLayer packed{};
    packed.parameters = glm::vec4(kindCode(layer.kind), layer.roughness, layer.ior, layer.coverage);
    switch (layer.kind) {
    case scene::LayerKind::DielectricCoat:
        packed.color = glm::vec4(layer.absorption, layer.thickness);
        break;
    case scene::LayerKind::Conductor:
        packed.color = glm::vec4(layer.complexIor ? layer.conductorEta : layer.conductorF0, 0.0f);
        packed.conductorK = glm::vec4(layer.conductorK, layer.complexIor ? 1.0f : 0.0f);
        break;
    case scene::LayerKind::Diffuse:
        packed.color = glm::vec4(layer.albedo, 0.0f);
        packed.base = glm::vec4(layer.metalness, layer.translucency, 0.0f, 0.0f);
        break;
    case scene::LayerKind::Dielectric:
        packed.color = glm::vec4(layer.absorption, 0.0f);
        break;
    }
    return packed;
}

void checkStack(const scene::Material& material) {
    const std::string where = "material '" + material.name + "': ";
    const std::size_t count = material.layers.size();
    if (count == 0)
        throw InputError(where + "has no layers");
    if (count > kMaxLayers)
        throw InputError(where + std::to_string(count) + " layers, at most " +
                         std::to_string(kMaxLayers) + " are supported");
    for (std::size_t i = 0; i < count; ++i) {
        const bool isCoat = material.layers[i].kind == scene::LayerKind::DielectricCoat;
        const bool isLast = i + 1 == count;
        if (isCoat && isLast)
            throw InputError(where + "the last layer must be a base (Conductor, Diffuse or "
                                     "Dielectric), not a DielectricCoat");
        if (!isCoat && !isLast)
            throw InputError(where + "layer " + std::to_string(i) +
                             " is a base (Conductor, Diffuse or Dielectric) but is not the last "
                             "layer; only DielectricCoat layers can lie above the base");
    }
}

// The GGX alpha of the material's widest specular lobe, before textures (which only scale
// roughness down); kNoSpecularLobe where no layer reflects specularly.
float widestSpecularAlpha(const Material& packed) {
    float widest = -1.0f;
    for (std::uint32_t i = 0; i < layerCount(packed); ++i) {
        const MaterialLayer& layer = packed.layers[i];
        // A diffuse layer reflects specularly only where part of it is metal.
        if (layerKind(layer) == kLayerDiffuse && layer.base.x <= 0.0f)
            continue;
        widest = std::max(widest, layerAlpha(layer));
    }
    return widest < 0.0f ? kNoSpecularLobe : widest;
}

} // namespace

Material toShadingMaterial(const scene::Material& material) {
    checkStack(material);
    Material packed{};
    for (std::size_t i = 0; i < material.layers.size(); ++i)
        packed.layers[i] = toShadingLayer(material.layers[i]);
    packed.emission = glm::vec4(material.emission, 0.0f);
    packed.info = glm::vec4(float(material.layers.size()), widestSpecularAlpha(packed), 0.0f, 0.0f);
    return packed;
}

} // namespace glint::shading
