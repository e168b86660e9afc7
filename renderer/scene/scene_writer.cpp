#include "scene/scene_writer.hpp"

#include "core/atomic_file.hpp"

#include <nlohmann/json.hpp>
#include <set>

namespace glint::scene {

namespace {

// Numbers are stored as float, so they print with the shortest digits that read back as the
// same float (a double would print 0.30000001192092896 for 0.3f).
using Json = nlohmann::basic_json<std::map, std::vector, std::string, bool, std::int64_t,
                                  std::uint64_t, float>;

Json vec(const glm::vec2& v) {
    return Json::array({v.x, v.y});
}
Json vec(const glm::vec3& v) {
    return Json::array({v.x, v.y, v.z});
}

template <typename Vector> Json vecArray(const std::vector<Vector>& values) {
    Json array = Json::array();
    for (const Vector& v : values)
        array.push_back(vec(v));
    return array;
}

// Names as written: unique within their array, as the format requires.
std::vector<std::string> uniqueNames(const std::vector<std::string>& names,
                                     const std::string& fallback) {
    std::set<std::string> used;
    std::vector<std::string> result;
    for (std::size_t i = 0; i < names.size(); ++i) {
        std::string name = names[i].empty() ? fallback + " " + std::to_string(i) : names[i];
        if (used.count(name) != 0)
            name += " #" + std::to_string(i);
        used.insert(name);
        result.push_back(std::move(name));
    }
    return result;
}

template <typename Item>
std::vector<std::string> namesOf(const std::vector<Item>& items, const std::string& fallback) {
    std::vector<std::string> names;
    for (const Item& item : items)
        names.push_back(item.name);
    return uniqueNames(names, fallback);
}

Json layerJson(const MaterialLayer& layer) {
    Json json = {{"roughness", layer.roughness}};
    switch (layer.kind) {
    case LayerKind::DielectricCoat:
        json["kind"] = "coat";
        json["ior"] = layer.ior;
        json["absorption"] = vec(layer.absorption);
        json["thickness"] = layer.thickness;
        json["coverage"] = layer.coverage;
        break;
    case LayerKind::Conductor:
        json["kind"] = "conductor";
        if (layer.complexIor) {
            json["eta"] = vec(layer.conductorEta);
            json["k"] = vec(layer.conductorK);
        } else {
            json["f0"] = vec(layer.conductorF0);
        }
        break;
    case LayerKind::Diffuse:
        json["kind"] = "diffuse";
        json["albedo"] = vec(layer.albedo);
        json["translucency"] = layer.translucency;
        json["metalness"] = layer.metalness;
        break;
    case LayerKind::Dielectric:
        json["kind"] = "dielectric";
        json["ior"] = layer.ior;
        json["absorption"] = vec(layer.absorption);
        break;
    }
    return json;
}

Json materialJson(const Material& material, const std::string& name,
                  const std::vector<std::string>& textureNames) {
    Json layers = Json::array();
    for (const MaterialLayer& layer : material.layers)
        layers.push_back(layerJson(layer));
    Json json = {{"name", name},
                 {"layers", layers},
                 {"emission", vec(material.emission)},
                 {"double_sided", material.doubleSided}};
    if (material.masked())
        json["alpha_cutoff"] = material.alphaCutoff;
    if (material.alphaBlend)
        json["alpha_blend"] = true;
    if (material.seeThrough())
        json["alpha"] = material.alpha;
    if (material.clearcoat)
        json["clearcoat"] = true;
    Json textures = {{"normal_scale", material.textures.normalScale}};
    for (const auto& [key, slot] : kTextureSlots)
        if (const int index = material.textures.*slot; index >= 0)
            textures[key] = textureNames[static_cast<std::size_t>(index)];
    json["textures"] = textures;
    return json;
}

Json textureJson(const TextureImage& texture, const std::string& name) {
    return {{"name", name},
            {"width", texture.width},
            {"height", texture.height},
            {"channels", texture.channels},
            {"srgb", texture.srgb},
            {"texels", texture.texels}};
}

Json meshJson(const Mesh& mesh, const std::string& name, const std::string& material) {
    Json triangles = Json::array();
    for (const glm::uvec3& t : mesh.triangles)
        triangles.push_back(Json::array({t.x, t.y, t.z}));
    Json shape = {{"positions", vecArray(mesh.positions)},
                  {"normals", vecArray(mesh.normals)},
                  {"triangles", triangles}};
    if (!mesh.uvs.empty())
        shape["uvs"] = vecArray(mesh.uvs);
    return {{"name", name}, {"material", material}, {"inline", shape}};
}

Json cameraJson(const Camera& camera) {
    Json json = {{"position", vec(camera.position)},
                 {"target", vec(camera.target)},
                 {"up", vec(camera.up)},
                 {"fov_degrees", camera.verticalFovDegrees}};
    if (!camera.path.empty()) {
        Json path = Json::array();
        for (const CameraKey& key : camera.path)
            path.push_back(
                {{"time", key.time}, {"position", vec(key.position)}, {"target", vec(key.target)}});
        json["path"] = path;
    }
    return json;
}

Json lightsJson(const std::vector<PunctualLight>& lights) {
    Json array = Json::array();
    for (const PunctualLight& light : lights) {
        const char* types[] = {"point", "spot", "directional"};
        Json json = {{"type", types[static_cast<int>(light.kind)]},
                     {"intensity", vec(light.intensity)}};
        if (!light.name.empty())
            json["name"] = light.name;
        if (light.kind != LightKind::Directional) {
            json["position"] = vec(light.position);
            if (light.range > 0.0f)
                json["range"] = light.range;
        }
        if (light.kind != LightKind::Point)
            json["direction"] = vec(light.direction);
        if (light.kind == LightKind::Spot) {
            json["inner_cone_degrees"] = light.innerConeDegrees;
            json["outer_cone_degrees"] = light.outerConeDegrees;
        }
        array.push_back(json);
    }
    return array;
}

Json environmentJson(const Environment& environment) {
    if (environment.kind == EnvironmentKind::Constant)
        return {{"kind", "constant"}, {"color", vec(environment.constant)}};
    return {{"kind", "sky"},
            {"zenith", vec(environment.zenith)},
            {"horizon", vec(environment.horizon)},
            {"ground", vec(environment.ground)}};
}

Json matrixJson(const glm::mat4& matrix) {
    Json values = Json::array();
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            values.push_back(matrix[column][row]);
    return values;
}

Json motionJson(const InstanceMotion& motion) {
    Json keys = Json::array();
    for (const MotionKey& key : motion.keys)
        keys.push_back({{"time", key.time},
                        {"translate", vec(key.pose.translation)},
                        {"rotate",
                         {{"axis", vec(glm::axis(key.pose.rotation))},
                          {"degrees", glm::degrees(glm::angle(key.pose.rotation))}}},
                        {"scale", vec(key.pose.scale)}});
    return {{"keys", keys}, {"repeat", motion.repeat}, {"object", matrixJson(motion.inner)}};
}

} // namespace

std::string formatSceneFile(const Scene& scene) {
    const std::vector<std::string> textureNames = namesOf(scene.textures, "texture");
    const std::vector<std::string> materialNames = namesOf(scene.materials, "material");
    const std::vector<std::string> meshNames = namesOf(scene.meshes, "mesh");
    Json document = {{"name", scene.name}};
    Json textures = Json::array();
    for (std::size_t i = 0; i < scene.textures.size(); ++i)
        textures.push_back(textureJson(scene.textures[i], textureNames[i]));
    document["textures"] = textures;
    Json materials = Json::array();
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        materials.push_back(materialJson(scene.materials[i], materialNames[i], textureNames));
    document["materials"] = materials;
    Json meshes = Json::array();
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
        meshes.push_back(
            meshJson(scene.meshes[i], meshNames[i], materialNames[scene.meshes[i].material]));
    document["meshes"] = meshes;
    Json instances = Json::array();
    for (const Instance& instance : scene.instances) {
        if (!instance.moves()) {
            instances.push_back(
                {{"mesh", meshNames[instance.mesh]}, {"matrix", matrixJson(instance.transform)}});
            continue;
        }
        instances.push_back({{"mesh", meshNames[instance.mesh]},
                             {"matrix", matrixJson(instance.motion.outer)},
                             {"motion", motionJson(instance.motion)}});
    }
    document["instances"] = instances;
    document["camera"] = cameraJson(scene.camera);
    if (scene.sun)
        document["sun"] = {{"direction", vec(scene.sun->direction)},
                           {"angular_radius_degrees", scene.sun->angularRadiusDegrees},
                           {"irradiance", vec(scene.sun->irradiance)}};
    if (!scene.lights.empty())
        document["lights"] = lightsJson(scene.lights);
    document["environment"] = environmentJson(scene.environment);
    return document.dump() + "\n";
}

void writeSceneFile(const Scene& scene, const std::filesystem::path& path) {
    checkWritable(path);
    writeTextAtomically(path, formatSceneFile(scene));
}

} // namespace glint::scene
