// The packed layer stack every tracer reads (std430, asserted in material_from_scene.hpp) and
// its accessors. Layers run top to bottom; every layer but the last is a DielectricCoat, the
// last is the base (Conductor, Diffuse or Dielectric).
#ifndef GLINT_SHADING_MATERIAL_LAYOUT_GLSL
#define GLINT_SHADING_MATERIAL_LAYOUT_GLSL

#include "shading/microfacet.glsl"
#include "shading/scene_features.glsl"

GLINT_SHADING_BEGIN

// Layer selection probabilities travel in a vec4, one component per layer.
const uint kMaxLayers = 4u;

const uint kLayerDielectricCoat = 0u;
const uint kLayerConductor = 1u;
const uint kLayerDiffuse = 2u;
const uint kLayerDielectric = 3u;

struct MaterialLayer { // std430: 4 x vec4 = 64 bytes
    vec4 color;      // rgb: Diffuse albedo / Conductor F0 (or eta when complex) /
                     // coat+Dielectric absorption (1/m); w: thickness (m)
    vec4 conductorK; // rgb: Conductor k when complex IOR; w: 1 if complex IOR else 0
    vec4 parameters; // x: kind, y: perceptual roughness, z: ior, w: coverage
    vec4 base;       // x: metalness, y: translucency, z, w: unused
};

struct Material {       // std430: kMaxLayers * 64 + 32 bytes
    MaterialLayer layers[kMaxLayers];
    vec4 emission;      // rgb emitted radiance
    vec4 info;          // x: layer count (float), y: GGX alpha of the widest specular lobe
                        // before textures (kNoSpecularLobe: none), zw unused
};
const uint kMaterialTexels = 4u * kMaxLayers + 2u; // vec4s per Material
const float kNoSpecularLobe = 2.0f;                 // above every alpha

// A layer at a run-time index, read and written with constant indices only: an array indexed
// at run time stays in memory, and a CPU Vulkan driver (lavapipe) then reads each of its words
// lane by lane, while constant indices keep the layers in registers. kMaxLayers is 4.
GLINT_FN MaterialLayer layerAt(IN(Material) m, uint i) {
    MaterialLayer layer = m.layers[0];
    if (i == 1u)
        layer = m.layers[1];
    if (i == 2u)
        layer = m.layers[2];
    if (i == 3u)
        layer = m.layers[3];
    return layer;
}

GLINT_FN void setLayerAt(INOUT(Material) m, uint i, IN(MaterialLayer) layer) {
    if (i == 0u)
        m.layers[0] = layer;
    if (i == 1u)
        m.layers[1] = layer;
    if (i == 2u)
        m.layers[2] = layer;
    if (i == 3u)
        m.layers[3] = layer;
}

GLINT_FN uint layerCount(IN(Material) m) {
    return uint(clamp(m.info.x, 1.0f, float(kMaxLayers)) + 0.5f);
}

GLINT_FN uint baseLayerIndex(IN(Material) m) { return layerCount(m) - 1u; }

GLINT_FN MaterialLayer baseLayer(IN(Material) m) { return layerAt(m, baseLayerIndex(m)); }

GLINT_FN uint layerKind(IN(MaterialLayer) layer) { return uint(layer.parameters.x + 0.5f); }

GLINT_FN float layerAlpha(IN(MaterialLayer) layer) { return ggxAlpha(layer.parameters.y); }

// Whether a layer is a Dielectric (glass) base: never in a pipeline specialised to a scene
// without glass, which so leaves glass's code out.
GLINT_FN bool isGlassLayer(IN(MaterialLayer) layer) {
    return sceneUses(kUsesGlass) && layerKind(layer) == kLayerDielectric;
}

GLINT_FN bool materialIsTransmissive(IN(Material) m) { return isGlassLayer(baseLayer(m)); }

// A single Diffuse layer with no metal and no translucency: f is its albedo / pi, all diffuse.
GLINT_FN bool materialIsLambertian(IN(Material) m) {
    MaterialLayer base = m.layers[0];
    return layerCount(m) == 1u && layerKind(base) == kLayerDiffuse && base.base.x <= 0.0f &&
           base.base.y <= 0.0f;
}

// Beer-Lambert transmittance of the glass interior over `distance` metres (the Dielectric base's
// absorption is a volume effect that the tracer applies between surfaces).
GLINT_FN vec3 interiorTransmittance(IN(Material) m, float distance) {
    MaterialLayer base = baseLayer(m);
    if (!isGlassLayer(base))
        return vec3(1.0f);
    return exp(-vec3(base.color) * distance);
}

// Opaque stacks are two-sided: seen from below they are the mirror image of the view from above.
GLINT_FN float materialSide(IN(Material) m, IN(vec3) wo) {
    return (!materialIsTransmissive(m) && wo.z < 0.0f) ? -1.0f : 1.0f;
}

GLINT_FN vec3 mirrorZ(IN(vec3) v, float side) { return vec3(v.x, v.y, side * v.z); }

GLINT_SHADING_END

#endif
