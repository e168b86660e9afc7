// The optional parts of the material model that a scene uses, so that a GPU pipeline can be
// specialised to leave out the rest. A CPU Vulkan device (lavapipe) runs both sides of every
// branch, even one that no lane of the vector takes, so code that a scene never needs (a texture
// lookup of a slot no material fills) still costs every pixel. Pipelines that bind a scene set
// the specialisation constant kSceneFeatures (constant_id kSceneFeaturesConstantId) to
// sceneFeatures(SceneData); elsewhere, and in C++, every feature is on.
#ifndef GLINT_SHADING_SCENE_FEATURES_GLSL
#define GLINT_SHADING_SCENE_FEATURES_GLSL

#include "shading/prelude.glsl"

GLINT_SHADING_BEGIN

// One bit per MaterialTextures slot; alpha (a mask or blend on some material); glass (a
// Dielectric base); local lights (emissive triangles or punctual lights); a sun; a gradient sky
// (else a constant environment).
const uint kUsesBaseColorTexture = 1u;
const uint kUsesRoughnessTexture = 2u;
const uint kUsesMetalnessTexture = 4u;
const uint kUsesNormalTexture = 8u;
const uint kUsesEmissionTexture = 16u;
const uint kUsesClearcoatTexture = 32u;
const uint kUsesClearcoatRoughnessTexture = 64u;
const uint kUsesAlpha = 128u;
const uint kUsesGlass = 256u;
const uint kUsesLocalLights = 512u;
const uint kUsesSun = 1024u;
const uint kUsesGradientSky = 2048u;
const uint kAllSceneFeatures = 0xffffffffu;

const uint kSceneFeaturesConstantId = 64u;
#ifdef __cplusplus
const uint kSceneFeatures = kAllSceneFeatures;
#else
layout(constant_id = kSceneFeaturesConstantId) const uint kSceneFeatures = kAllSceneFeatures;
#endif

GLINT_FN bool sceneUses(uint feature) { return (kSceneFeatures & feature) != 0u; }

GLINT_SHADING_END

#endif
