#pragma once
// Converts a parsed glTF 2.0 model into glint's scene model, checking every reference, every
// accessor range and every vertex index.
//
// Geometry: one glint mesh per triangle primitive (TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN;
// points and lines are skipped), one instance per primitive of every node reached from the
// default scene (or the first scene), with the node's world transform. Missing normals become
// flat normals (glTF's rule); zero or non-finite normals are repaired; tangents are generated
// where a normal map is used and the file has none.
//
// Materials (metallic-roughness) become layer stacks, top to bottom:
//   KHR_materials_clearcoat, if present: DielectricCoat, ior 1.5,
//       roughness = clearcoatRoughnessFactor, coverage = clearcoatFactor;
//   DielectricCoat, ior 1.5, roughness = roughnessFactor (glTF's dielectric specular, F0 0.04);
//   Diffuse, albedo = baseColorFactor.rgb, roughness = roughnessFactor,
//       metalness = metallicFactor (the base turns into a conductor with F0 = albedo).
// At metalness 1 the coat still adds its 4% reflection over the metal; glTF has none there.
// KHR_materials_transmission >= 0.5 replaces the coat and the diffuse base by a Dielectric base
// with KHR_materials_ior's ior and KHR_materials_volume's attenuation as absorption.
// Emission = emissiveFactor (times KHR_materials_emissive_strength). Textures: baseColorTexture
// (sRGB) -> baseColor; metallicRoughnessTexture -> roughness (green) and metalness (blue);
// normalTexture -> normal with its scale; emissiveTexture (sRGB) -> emission;
// KHR_materials_clearcoat's clearcoatTexture (red) -> clearcoat, clearcoatRoughnessTexture
// (green) -> clearcoatRoughness, on the clearcoat layer (Material::clearcoat). The texture
// coordinates are the set the material's textures read, with their KHR_texture_transform applied
// (gltf_uv_mapping.hpp). Camera: the perspective camera of the first node (in node order) reached
// from the scene that has one, with its yfov (its aspectRatio is not applied: the render's size
// decides); an orthographic one there is an error. Animations: the first animation's node channels
// (gltf_animation.hpp). Lights: KHR_lights_punctual's point, spot and directional lights
// (gltf_lights.hpp); a light on an animated node is an error. Alpha: MASK becomes an alpha mask
// (Material::alphaCutoff), BLEND stochastic transparency (Material::alphaBlend). Not carried over:
// occlusion and clearcoat normal textures, samplers (textures repeat), skins, morph targets.

#include "scene/scene.hpp"

#include <optional>
#include <string>

namespace tinygltf {
class Model;
}

namespace glint::scene {

struct GltfScene {
    // Meshes, materials, textures, instances and punctual lights; camera, sun and environment
    // keep their defaults.
    Scene scene;
    std::optional<Camera> camera; // the file's, when it has one
};

// `file` names the source in messages. `readCamera`: convert the file's camera (a file opened
// directly); an included file's camera is not used, so an unsupported one there is no error.
GltfScene convertGltfModel(const tinygltf::Model& model, const std::string& file, bool readCamera);

} // namespace glint::scene
