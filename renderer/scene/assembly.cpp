#include "scene/assembly.hpp"

#include "scene/mesh_tools.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace glint::scene {

std::uint32_t addMaterial(Scene& scene, Material material) {
    scene.materials.push_back(std::move(material));
    return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

std::uint32_t addTexture(Scene& scene, TextureImage texture) {
    scene.textures.push_back(std::move(texture));
    return static_cast<std::uint32_t>(scene.textures.size() - 1);
}

std::uint32_t addMesh(Scene& scene, Mesh mesh, std::uint32_t material) {
    mesh.material = material;
    scene.meshes.push_back(std::move(mesh));
    return static_cast<std::uint32_t>(scene.meshes.size() - 1);
}

void addInstance(Scene& scene, std::uint32_t mesh, const glm::mat4& transform) {
    scene.instances.push_back({mesh, transform});
}

std::uint32_t appendAssets(Scene& scene, const Scene& part) {
    const auto meshBase = static_cast<std::uint32_t>(scene.meshes.size());
    const auto materialBase = static_cast<std::uint32_t>(scene.materials.size());
    const auto textureBase = static_cast<int>(scene.textures.size());
    scene.textures.insert(scene.textures.end(), part.textures.begin(), part.textures.end());
    for (Material material : part.materials) {
        for (const auto& [key, slot] : kTextureSlots)
            if (int& texture = material.textures.*slot; texture >= 0)
                texture += textureBase;
        scene.materials.push_back(std::move(material));
    }
    for (Mesh mesh : part.meshes) {
        mesh.material += materialBase;
        scene.meshes.push_back(std::move(mesh));
    }
    return meshBase;
}

glm::mat4 placement(const glm::vec3& translation, float yawRadians, const glm::vec3& scale) {
    const glm::mat4 moved = glm::translate(glm::mat4(1.0f), translation);
    const glm::mat4 turned = glm::rotate(moved, yawRadians, glm::vec3(0, 1, 0));
    return glm::scale(turned, scale);
}

bool isTextured(const Material& material) {
    return std::any_of(kTextureSlots.begin(), kTextureSlots.end(), [&material](const auto& slot) {
        return material.textures.*slot.second >= 0;
    });
}

void finishScene(Scene& scene) {
    for (Mesh& mesh : scene.meshes) {
        const Material& material = scene.materials[mesh.material];
        if (material.textures.normal >= 0 && mesh.tangents.empty() && !mesh.uvs.empty())
            generateTangents(mesh);
    }
}

Camera cameraFraming(const Bounds& bounds, float verticalFovDegrees) {
    const glm::vec3 centre = 0.5f * (bounds.min + bounds.max);
    const float radius = std::max(0.5f * bounds.extent(), 1e-3f);
    const float halfFov = glm::radians(0.5f * verticalFovDegrees);
    const glm::vec3 direction = glm::normalize(glm::vec3(0.35f, 0.3f, 1.0f));
    Camera camera;
    camera.target = centre;
    camera.position = centre + direction * (1.1f * radius / std::sin(halfFov));
    camera.verticalFovDegrees = verticalFovDegrees;
    return camera;
}

Sun defaultSun() {
    Sun sun;
    sun.direction = glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f));
    return sun;
}

} // namespace glint::scene
