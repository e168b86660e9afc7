#pragma once
// Helpers shared by the scene tests: invariants every loaded scene must satisfy, and checks of
// InputError messages.

#include "core/error.hpp"
#include "scene/mesh_tools.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace glint::scene::testing {

inline const std::filesystem::path assimpModels = "/usr/share/assimp/models";
inline const std::filesystem::path sceneDirectory = GLINT_SCENES_DIR;

inline void expectNear(const glm::vec3& actual, const glm::vec3& expected,
                       float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// Invariants the renderer relies on: valid references, unit normals, tangents where a normal map
// is used, stacks that end in exactly one base layer, texel counts that match the size.
inline void expectValidScene(const Scene& scene) {
    ASSERT_FALSE(scene.instances.empty());
    for (const Instance& instance : scene.instances)
        ASSERT_LT(instance.mesh, scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) {
        ASSERT_EQ(meshProblem(mesh), "") << mesh.name;
        ASSERT_EQ(mesh.normals.size(), mesh.positions.size()) << mesh.name;
        ASSERT_LT(mesh.material, scene.materials.size()) << mesh.name;
        for (const glm::vec3& n : mesh.normals)
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f) << mesh.name;
        if (scene.materials[mesh.material].textures.normal >= 0) {
            EXPECT_EQ(mesh.tangents.size(), mesh.positions.size()) << mesh.name;
        }
    }
    for (const Material& material : scene.materials) {
        ASSERT_FALSE(material.layers.empty()) << material.name;
        for (std::size_t i = 0; i + 1 < material.layers.size(); ++i)
            EXPECT_EQ(material.layers[i].kind, LayerKind::DielectricCoat) << material.name;
        EXPECT_NE(material.layers.back().kind, LayerKind::DielectricCoat) << material.name;
        for (const auto& [key, slot] : kTextureSlots)
            EXPECT_LT(material.textures.*slot, static_cast<int>(scene.textures.size()))
                << material.name << " " << key;
    }
    for (const TextureImage& texture : scene.textures)
        EXPECT_EQ(texture.texels.size(),
                  static_cast<std::size_t>(texture.width) * texture.height * texture.channels)
            << texture.name;
}

// Runs `load`, which must throw InputError whose message contains every one of `parts`.
inline void expectInputError(const std::function<void()>& load,
                             const std::vector<std::string>& parts) {
    try {
        load();
        ADD_FAILURE() << "no InputError; expected one mentioning '" << parts.front() << "'";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        for (const std::string& part : parts)
            EXPECT_NE(message.find(part), std::string::npos)
                << "message: " << message << "\nexpected to contain: " << part;
    }
}

} // namespace glint::scene::testing
