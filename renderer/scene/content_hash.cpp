#include "scene/content_hash.hpp"

#include "core/hash.hpp"

#include <span>

namespace glint::scene {

namespace {

// Bumped whenever what is hashed changes, so old and new hashes never match by accident.
constexpr std::string_view hashLayout = "glint.scene.v1";

template <typename Vector> std::span<const float> floatsOf(const std::vector<Vector>& values) {
    static_assert(sizeof(Vector) == sizeof(float) * Vector::length(), "tightly packed vectors");
    return {reinterpret_cast<const float*>(values.data()), values.size() * Vector::length()};
}

void add(ContentHasher& hasher, const glm::vec3& v) {
    hasher.add(v.x).add(v.y).add(v.z);
}

void add(ContentHasher& hasher, const Mesh& mesh) {
    hasher.add(floatsOf(mesh.positions)).add(floatsOf(mesh.normals));
    hasher.add(floatsOf(mesh.tangents)).add(floatsOf(mesh.uvs));
    hasher.add(std::uint64_t{mesh.triangles.size()});
    for (const glm::uvec3& t : mesh.triangles)
        hasher.add(t.x).add(t.y).add(t.z);
    hasher.add(mesh.material);
}

void add(ContentHasher& hasher, const MaterialLayer& layer) {
    hasher.add(static_cast<std::uint32_t>(layer.kind)).add(layer.roughness).add(layer.ior);
    add(hasher, layer.conductorF0);
    hasher.add(layer.complexIor);
    add(hasher, layer.conductorEta);
    add(hasher, layer.conductorK);
    add(hasher, layer.albedo);
    hasher.add(layer.translucency).add(layer.metalness).add(layer.coverage);
    add(hasher, layer.absorption);
    hasher.add(layer.thickness);
}

void add(ContentHasher& hasher, const Material& material) {
    hasher.add(std::uint64_t{material.layers.size()});
    for (const MaterialLayer& layer : material.layers)
        add(hasher, layer);
    add(hasher, material.emission);
    const MaterialTextures& t = material.textures;
    hasher.add(t.baseColor).add(t.roughness).add(t.metalness).add(t.normal).add(t.normalScale);
    hasher.add(material.doubleSided);
    // What later versions added counts only where it is used: older scenes keep their hashes.
    for (const int slot : {t.emission, t.clearcoat, t.clearcoatRoughness})
        if (slot >= 0)
            hasher.add(slot);
    if (material.clearcoat)
        hasher.add(std::string_view("clearcoat"));
    if (material.seeThrough())
        hasher.add(material.alphaCutoff).add(material.alpha);
    if (material.alphaBlend)
        hasher.add(std::string_view("alpha blend"));
}

void add(ContentHasher& hasher, const Camera& camera) {
    add(hasher, camera.position);
    add(hasher, camera.target);
    add(hasher, camera.up);
    hasher.add(camera.verticalFovDegrees).add(std::uint64_t{camera.path.size()});
    for (const CameraKey& key : camera.path) {
        hasher.add(key.time);
        add(hasher, key.position);
        add(hasher, key.target);
    }
}

} // namespace

std::uint64_t contentHash(const Scene& scene) {
    ContentHasher hasher;
    hasher.add(hashLayout).add(std::uint64_t{scene.meshes.size()});
    for (const Mesh& mesh : scene.meshes)
        add(hasher, mesh);
    hasher.add(std::uint64_t{scene.instances.size()});
    for (const Instance& instance : scene.instances) {
        hasher.add(instance.mesh);
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 4; ++row)
                hasher.add(instance.transform[column][row]);
    }
    hasher.add(std::uint64_t{scene.materials.size()});
    for (const Material& material : scene.materials)
        add(hasher, material);
    hasher.add(std::uint64_t{scene.textures.size()});
    for (const TextureImage& texture : scene.textures) {
        hasher.add(texture.width).add(texture.height).add(texture.channels).add(texture.srgb);
        hasher.add(std::span<const float>(texture.texels));
    }
    add(hasher, scene.camera);
    hasher.add(scene.sun.has_value());
    if (scene.sun) {
        add(hasher, scene.sun->direction);
        hasher.add(scene.sun->angularRadiusDegrees);
        add(hasher, scene.sun->irradiance);
    }
    // Only a scene with punctual lights hashes them, so the hashes of all others (and the
    // references stored under them) stay as they were.
    if (!scene.lights.empty()) {
        hasher.add(std::uint64_t{scene.lights.size()});
        for (const PunctualLight& light : scene.lights) {
            hasher.add(static_cast<std::uint32_t>(light.kind));
            add(hasher, light.position);
            add(hasher, light.direction);
            add(hasher, light.intensity);
            hasher.add(light.range).add(light.innerConeDegrees).add(light.outerConeDegrees);
        }
    }
    const Environment& environment = scene.environment;
    hasher.add(static_cast<std::uint32_t>(environment.kind));
    for (const glm::vec3& colour :
         {environment.constant, environment.zenith, environment.horizon, environment.ground})
        add(hasher, colour);
    return hasher.value();
}

std::string contentHashHex(const Scene& scene) {
    return hashHex(contentHash(scene));
}

} // namespace glint::scene
