#include "scene/gltf_convert.hpp"

#include "scene/assembly.hpp"
#include "scene/gltf_accessor.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_image.hpp"
#include "scene/gltf_lights.hpp"
#include "scene/gltf_uv_mapping.hpp"
#include "scene/mesh_tools.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <numbers>
#include <optional>

namespace glint::scene {

namespace {

std::string indexed(const std::string& collection, std::size_t index) {
    return collection + "[" + std::to_string(index) + "]";
}

template <typename T>
const T& element(const std::vector<T>& items, int index, const std::string& collection,
                 const std::string& path, const GltfErrors& errors) {
    if (index < 0 || static_cast<std::size_t>(index) >= items.size())
        errors.fail(path, collection + "[" + std::to_string(index) +
                              "] does not exist (there are " + std::to_string(items.size()) + ")");
    return items[static_cast<std::size_t>(index)];
}

bool isFinite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                return false;
    return true;
}

template <int N> glm::vec<N, float> vectorOf(const std::vector<double>& values) {
    glm::vec<N, float> v(0.0f);
    for (int i = 0; i < N; ++i)
        v[i] = static_cast<float>(values[static_cast<std::size_t>(i)]);
    return v;
}

class Converter {
public:
    Converter(const tinygltf::Model& model, const std::string& file, bool readCamera)
        : model_(model)
        , errors_{file}
        , readCamera_(readCamera) {}

    GltfScene run() {
        if (model_.scenes.empty())
            errors_.fail("scenes", "the file defines no scene");
        const int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
        const tinygltf::Scene& root =
            element(model_.scenes, sceneIndex, "scenes", "scene", errors_);
        animations_ = readNodeAnimations(model_, errors_);
        addNodeTrees(root, indexed("scenes", static_cast<std::size_t>(sceneIndex)));
        if (scene_.instances.empty())
            errors_.fail(indexed("scenes", static_cast<std::size_t>(sceneIndex)),
                         "the scene contains no triangles");
        for (const auto& [node, light] : nodeLights_)
            scene_.lights.push_back(light);
        finishScene(scene_);
        GltfScene result{std::move(scene_), std::nullopt};
        if (readCamera_ && cameraNode_)
            convertCamera(*cameraNode_, result);
        return result;
    }

private:
    enum class Visit { Unseen, Entered, Done };

    struct CameraNode {
        std::size_t index;
        glm::mat4 world;
    };

    // glTF cameras look down their node's -Z with +Y up.
    void convertCamera(const CameraNode& node, GltfScene& result) const {
        const std::string nodePath = indexed("nodes", node.index);
        const tinygltf::Camera& camera = element(model_.cameras, model_.nodes[node.index].camera,
                                                 "cameras", nodePath + ".camera", errors_);
        const std::string path =
            indexed("cameras", static_cast<std::size_t>(model_.nodes[node.index].camera));
        if (camera.type != "perspective")
            errors_.fail(path, "camera type '" + camera.type +
                                   "' is not supported (glint's cameras are perspective)");
        const double yfov = camera.perspective.yfov;
        if (!(yfov > 0.0 && yfov < std::numbers::pi))
            errors_.fail(path + ".perspective.yfov", "must be in (0, pi) radians");
        const glm::vec3 position(node.world[3]);
        const glm::vec3 forward = -glm::vec3(node.world[2]);
        const glm::vec3 up(node.world[1]);
        if (!(glm::length(forward) > 0.0f) || !(glm::length(up) > 0.0f))
            errors_.fail(nodePath, "the camera's transform has no direction");
        Camera out;
        out.position = position;
        out.target = position + glm::normalize(forward);
        out.up = glm::normalize(up);
        out.verticalFovDegrees = static_cast<float>(glm::degrees(yfov));
        result.camera = out;
    }

    // Depth first with an explicit stack (a deep hierarchy must not exhaust the call stack); a
    // node entered twice is a cycle or a node with two parents, both invalid in glTF.
    void addNodeTrees(const tinygltf::Scene& root, const std::string& path) {
        std::vector<Visit> visits(model_.nodes.size(), Visit::Unseen);
        struct Step {
            int node;
            glm::mat4 parent; // at time 0
            bool leaving;
            std::optional<InstanceMotion> motion; // of the animated ancestor, if any
        };
        std::vector<Step> stack;
        for (std::size_t i = 0; i < root.nodes.size(); ++i) {
            element(model_.nodes, root.nodes[i], "nodes", path + ".nodes", errors_);
            stack.push_back({root.nodes[i], glm::mat4(1.0f), false, std::nullopt});
        }
        while (!stack.empty()) {
            const Step step = stack.back();
            stack.pop_back();
            const auto index = static_cast<std::size_t>(step.node);
            if (step.leaving) {
                visits[index] = Visit::Done;
                continue;
            }
            const std::string nodePath = indexed("nodes", index);
            if (visits[index] == Visit::Entered)
                errors_.fail(nodePath, "the node is its own ancestor (the hierarchy has a cycle)");
            if (visits[index] == Visit::Done)
                errors_.fail(nodePath, "the node is reached twice (it has more than one parent "
                                       "or is listed twice)");
            visits[index] = Visit::Entered;
            const tinygltf::Node& node = model_.nodes[index];
            // An animated node's keys replace its local transform; the nodes below it ride on
            // its motion (one animated node per branch: the motion model has one keyed frame).
            std::optional<InstanceMotion> motion = step.motion;
            if (const auto keys = animations_.find(step.node); keys != animations_.end()) {
                if (motion)
                    errors_.fail(nodePath, "the node is animated below an animated node (nested "
                                           "animation is not supported)");
                motion = InstanceMotion{.outer = step.parent, .keys = keys->second};
            } else if (motion) {
                motion->inner = motion->inner * localTransform(node, nodePath);
            }
            const glm::mat4 world =
                motion ? motion->transformAt(0.0f) : step.parent * localTransform(node, nodePath);
            if (!isFinite(world))
                errors_.fail(nodePath, "the world transform is not finite");
            if (node.mesh != -1)
                for (std::uint32_t mesh : meshesOf(node.mesh, nodePath + ".mesh"))
                    scene_.instances.push_back({mesh, world, motion.value_or(InstanceMotion{})});
            if (const auto light = gltfNodeLight(model_, node, world, nodePath, errors_)) {
                if (motion)
                    errors_.fail(nodePath, "the node carries a light and is animated or below an "
                                           "animated node (moving lights are not supported)");
                nodeLights_.emplace(index, *light);
            }
            if (node.camera != -1 && (!cameraNode_ || cameraNode_->index > index))
                cameraNode_ = CameraNode{index, world};
            stack.push_back({step.node, world, true, std::nullopt});
            for (int child : node.children) {
                element(model_.nodes, child, "nodes", nodePath + ".children", errors_);
                stack.push_back({child, world, false, motion});
            }
        }
    }

    glm::mat4 localTransform(const tinygltf::Node& node, const std::string& path) const {
        if (!node.matrix.empty()) {
            if (node.matrix.size() != 16)
                errors_.fail(path + ".matrix", "expected 16 numbers");
            glm::mat4 m;
            for (int i = 0; i < 16; ++i)
                glm::value_ptr(m)[i] = static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
            return m; // column-major in both glTF and GLM
        }
        glm::mat4 m(1.0f);
        if (!node.translation.empty()) {
            if (node.translation.size() != 3)
                errors_.fail(path + ".translation", "expected 3 numbers");
            m[3] = glm::vec4(vectorOf<3>(node.translation), 1.0f);
        }
        if (!node.rotation.empty()) {
            if (node.rotation.size() != 4)
                errors_.fail(path + ".rotation", "expected 4 numbers");
            const glm::vec4 xyzw = vectorOf<4>(node.rotation);
            const float length = glm::length(xyzw);
            if (!(length > 0.0f) || !std::isfinite(length))
                errors_.fail(path + ".rotation", "the quaternion has no direction");
            const glm::quat q(xyzw.w / length, xyzw.x / length, xyzw.y / length, xyzw.z / length);
            m = m * glm::mat4_cast(q);
        }
        if (!node.scale.empty()) {
            if (node.scale.size() != 3)
                errors_.fail(path + ".scale", "expected 3 numbers");
            const glm::vec3 s = vectorOf<3>(node.scale);
            m[0] *= s.x;
            m[1] *= s.y;
            m[2] *= s.z;
        }
        return m;
    }

    const std::vector<std::uint32_t>& meshesOf(int meshIndex, const std::string& path) {
        const tinygltf::Mesh& mesh = element(model_.meshes, meshIndex, "meshes", path, errors_);
        const auto [entry, isNew] = meshes_.try_emplace(meshIndex);
        if (!isNew)
            return entry->second;
        const std::string meshPath = indexed("meshes", static_cast<std::size_t>(meshIndex));
        for (std::size_t i = 0; i < mesh.primitives.size(); ++i) {
            const std::string primitivePath = meshPath + "." + indexed("primitives", i);
            const int mode = mesh.primitives[i].mode;
            if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP)
                continue;
            const std::uint32_t material =
                materialOf(mesh.primitives[i].material, primitivePath + ".material");
            const UvMapping& uvMapping = uvMappings_.at(material);
            std::optional<Mesh> converted = primitive(mesh.primitives[i], primitivePath, uvMapping);
            if (!converted)
                continue;
            converted->name = (mesh.name.empty() ? meshPath : mesh.name) + "#" + std::to_string(i);
            if (isTextured(scene_.materials[material]) && converted->uvs.empty())
                errors_.fail(primitivePath, "its material is textured, but the primitive has no "
                                            "TEXCOORD_" +
                                                std::to_string(uvMapping.set));
            entry->second.push_back(addMesh(scene_, std::move(*converted), material));
        }
        return entry->second;
    }

    std::vector<float> attribute(const tinygltf::Primitive& primitive, const char* semantic,
                                 int components, ComponentRule rule, std::size_t vertexCount,
                                 const std::string& path) const {
        const auto found = primitive.attributes.find(semantic);
        if (found == primitive.attributes.end())
            return {};
        const std::string attributePath = path + ".attributes." + semantic;
        std::vector<float> values =
            readFloatAccessor(model_, found->second, components, rule, attributePath, errors_);
        if (values.size() != vertexCount * static_cast<std::size_t>(components))
            errors_.fail(attributePath, std::to_string(values.size() / components) +
                                            " elements, but POSITION has " +
                                            std::to_string(vertexCount));
        return values;
    }

    // Points and lines are skipped by the caller.
    std::optional<Mesh> primitive(const tinygltf::Primitive& primitive, const std::string& path,
                                  const UvMapping& uvMapping) {
        const int mode = primitive.mode;
        if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN)
            errors_.fail(path + ".mode", "unknown primitive mode " + std::to_string(mode));
        const auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end())
            errors_.fail(path + ".attributes", "no POSITION attribute");
        const std::vector<float> positions =
            readFloatAccessor(model_, position->second, 3, ComponentRule::Float,
                              path + ".attributes.POSITION", errors_);
        const std::size_t vertexCount = positions.size() / 3;
        const std::vector<float> normals =
            attribute(primitive, "NORMAL", 3, ComponentRule::Float, vertexCount, path);
        const std::vector<float> tangents =
            attribute(primitive, "TANGENT", 4, ComponentRule::Float, vertexCount, path);
        const std::string uvSet = "TEXCOORD_" + std::to_string(uvMapping.set);
        const std::vector<float> uvs = attribute(
            primitive, uvSet.c_str(), 2, ComponentRule::FloatOrNormalised, vertexCount, path);
        Mesh mesh;
        for (std::size_t i = 0; i < vertexCount; ++i) {
            mesh.positions.emplace_back(positions[3 * i], positions[3 * i + 1],
                                        positions[3 * i + 2]);
            if (!normals.empty())
                mesh.normals.emplace_back(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
            if (!tangents.empty())
                mesh.tangents.emplace_back(tangents[4 * i], tangents[4 * i + 1],
                                           tangents[4 * i + 2], tangents[4 * i + 3] < 0 ? -1 : 1);
            if (!uvs.empty())
                mesh.uvs.push_back(uvMapping.apply(glm::vec2(uvs[2 * i], uvs[2 * i + 1])));
        }
        mesh.triangles = triangles(primitive, mode, vertexCount, path);
        if (mesh.triangles.empty())
            return std::nullopt;
        if (const std::string problem = meshProblem(mesh); !problem.empty())
            errors_.fail(path, problem);
        if (mesh.normals.empty()) {
            generateFlatNormals(mesh);
        } else {
            repairNormals(mesh);
            normaliseTangents(mesh);
        }
        return mesh;
    }

    // Tangents of zero length cannot be repaired individually; such a set is dropped and, where
    // a normal map needs it, generated again.
    static void normaliseTangents(Mesh& mesh) {
        for (glm::vec4& t : mesh.tangents) {
            const float length = glm::length(glm::vec3(t));
            if (!(length > 1e-12f)) {
                mesh.tangents.clear();
                return;
            }
            t = glm::vec4(glm::vec3(t) / length, t.w);
        }
    }

    std::vector<glm::uvec3> triangles(const tinygltf::Primitive& primitive, int mode,
                                      std::size_t vertexCount, const std::string& path) const {
        std::vector<std::uint32_t> corners;
        if (primitive.indices >= 0) {
            corners = readIndexAccessor(model_, primitive.indices, path + ".indices", errors_);
        } else {
            corners.resize(vertexCount);
            for (std::size_t i = 0; i < vertexCount; ++i)
                corners[i] = static_cast<std::uint32_t>(i);
        }
        for (std::size_t i = 0; i < corners.size(); ++i)
            if (corners[i] >= vertexCount)
                errors_.fail(path + ".indices",
                             "index " + std::to_string(i) + " is " + std::to_string(corners[i]) +
                                 ", but POSITION has " + std::to_string(vertexCount) + " vertices");
        if (mode == TINYGLTF_MODE_TRIANGLES && corners.size() % 3 != 0)
            errors_.fail(path, std::to_string(corners.size()) +
                                   (primitive.indices >= 0 ? " indices" : " vertices") +
                                   " do not form whole triangles");
        std::vector<glm::uvec3> result;
        const auto add = [&result](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            if (a != b && b != c && a != c) // strips use repeated corners as separators
                result.emplace_back(a, b, c);
        };
        if (mode == TINYGLTF_MODE_TRIANGLES)
            for (std::size_t i = 0; i + 2 < corners.size(); i += 3)
                add(corners[i], corners[i + 1], corners[i + 2]);
        else
            for (std::size_t i = 0; i + 2 < corners.size(); ++i) {
                if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
                    add(corners[0], corners[i + 1], corners[i + 2]);
                else if (i % 2 == 0)
                    add(corners[i], corners[i + 1], corners[i + 2]);
                else // odd strip triangles are flipped to keep the winding
                    add(corners[i + 1], corners[i], corners[i + 2]);
            }
        return result;
    }

    std::uint32_t materialOf(int index, const std::string& path) {
        if (const auto found = materials_.find(index); found != materials_.end())
            return found->second;
        // A primitive without a material gets glTF's default: white, fully metallic and rough.
        const tinygltf::Material fallback = [] {
            tinygltf::Material m;
            m.name = "glTF default";
            m.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
            m.pbrMetallicRoughness.metallicFactor = 1.0;
            m.pbrMetallicRoughness.roughnessFactor = 1.0;
            m.emissiveFactor = {0.0, 0.0, 0.0};
            return m;
        }();
        const tinygltf::Material& source =
            index < 0 ? fallback : element(model_.materials, index, "materials", path, errors_);
        const std::string materialPath =
            index < 0 ? path : indexed("materials", static_cast<std::size_t>(index));
        const GltfMaterialTextures textures = gltfMaterialTextures(source, materialPath, errors_);
        const std::uint32_t converted =
            addMaterial(scene_, material(source, textures, materialPath));
        materials_.emplace(index, converted);
        uvMappings_.emplace(converted, gltfUvMapping(textures, errors_));
        return converted;
    }

    Material material(const tinygltf::Material& source, const GltfMaterialTextures& textureRefs,
                      const std::string& path) {
        const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() != 4)
            errors_.fail(path + ".pbrMetallicRoughness.baseColorFactor", "expected 4 numbers");
        if (source.emissiveFactor.size() != 3)
            errors_.fail(path + ".emissiveFactor", "expected 3 numbers");
        const auto unit = [](double v) { return std::clamp(static_cast<float>(v), 0.0f, 1.0f); };
        Material material;
        material.name = source.name;
        material.doubleSided = source.doubleSided;
        if (source.alphaMode == "MASK") {
            if (!(source.alphaCutoff >= 0.0 && source.alphaCutoff <= 1.0))
                errors_.fail(path + ".alphaCutoff", "must be in [0, 1]");
            material.alphaCutoff = static_cast<float>(source.alphaCutoff);
            material.alpha = unit(pbr.baseColorFactor[3]);
        } else if (source.alphaMode == "BLEND") {
            material.alphaBlend = true;
            material.alpha = unit(pbr.baseColorFactor[3]);
        } else if (source.alphaMode != "OPAQUE") {
            errors_.fail(path + ".alphaMode",
                         "unknown alpha mode '" + source.alphaMode + "' (OPAQUE, MASK, BLEND are)");
        }
        const float roughness = unit(pbr.roughnessFactor);
        if (const auto clearcoat = source.extensions.find("KHR_materials_clearcoat");
            clearcoat != source.extensions.end()) {
            MaterialLayer coat;
            coat.kind = LayerKind::DielectricCoat;
            coat.coverage = unit(number(clearcoat->second, "clearcoatFactor", 0.0));
            coat.roughness = unit(number(clearcoat->second, "clearcoatRoughnessFactor", 0.0));
            if (coat.coverage > 0.0f) {
                material.layers.push_back(coat);
                material.clearcoat = true;
            }
        }
        if (const auto glass = glassBase(source, roughness, path)) {
            material.layers.push_back(*glass);
        } else {
            MaterialLayer specular;
            specular.kind = LayerKind::DielectricCoat;
            specular.roughness = roughness;
            material.layers.push_back(specular);
            MaterialLayer base;
            base.kind = LayerKind::Diffuse;
            base.albedo = glm::clamp(glm::vec3(vectorOf<4>(pbr.baseColorFactor)), 0.0f, 1.0f);
            base.roughness = roughness;
            base.metalness = unit(pbr.metallicFactor);
            material.layers.push_back(base);
        }
        float strength = 1.0f;
        if (const auto emissive = source.extensions.find("KHR_materials_emissive_strength");
            emissive != source.extensions.end())
            strength = static_cast<float>(number(emissive->second, "emissiveStrength", 1.0));
        material.emission =
            glm::max(vectorOf<3>(source.emissiveFactor) * strength, glm::vec3(0.0f));
        MaterialTextures& textures = material.textures;
        textures.baseColor = texture(textureRefs.baseColor, true);
        textures.roughness = texture(textureRefs.metallicRoughness, false);
        textures.metalness = textures.roughness;
        textures.normal = texture(textureRefs.normal, false);
        textures.normalScale = static_cast<float>(source.normalTexture.scale);
        if (material.emission != glm::vec3(0.0f)) // glTF's emissive factor defaults to black
            textures.emission = texture(textureRefs.emissive, true);
        if (material.clearcoat) {
            textures.clearcoat = texture(textureRefs.clearcoat, false);
            textures.clearcoatRoughness = texture(textureRefs.clearcoatRoughness, false);
        }
        return material;
    }

    // KHR_materials_transmission (with _ior and _volume): a transmissionFactor of 0.5 or more
    // makes the base glass, glint's Dielectric layer (its own Fresnel reflection replaces the
    // 4% specular coat), refracting with the file's ior and absorbing inside as the volume's
    // attenuation says. Below 0.5 the base stays opaque: glint's stack has no partly
    // transmissive base.
    std::optional<MaterialLayer> glassBase(const tinygltf::Material& source, float roughness,
                                           const std::string& path) const {
        const auto extension = [&source](const char* name) -> const tinygltf::Value* {
            const auto found = source.extensions.find(name);
            return found == source.extensions.end() ? nullptr : &found->second;
        };
        const tinygltf::Value* transmission = extension("KHR_materials_transmission");
        if (!transmission || number(*transmission, "transmissionFactor", 0.0) < 0.5)
            return std::nullopt;
        MaterialLayer glass;
        glass.kind = LayerKind::Dielectric;
        glass.roughness = roughness;
        if (const tinygltf::Value* ior = extension("KHR_materials_ior")) {
            const double value = number(*ior, "ior", 1.5);
            if (!(value >= 1.0 && value <= 4.0))
                errors_.fail(path + ".extensions.KHR_materials_ior.ior", "must be in [1, 4]");
            glass.ior = static_cast<float>(value);
        }
        if (const tinygltf::Value* volume = extension("KHR_materials_volume")) {
            const std::string volumePath = path + ".extensions.KHR_materials_volume";
            const double distance = number(*volume, "attenuationDistance", INFINITY);
            if (!(distance > 0.0))
                errors_.fail(volumePath + ".attenuationDistance", "must be greater than 0");
            glm::vec3 color(1.0f);
            if (volume->Has("attenuationColor")) {
                const tinygltf::Value& value = volume->Get("attenuationColor");
                for (int c = 0; c < 3; ++c)
                    color[c] = static_cast<float>(value.Get(c).GetNumberAsDouble());
                if (glm::any(glm::lessThan(color, glm::vec3(0.0f))) ||
                    glm::any(glm::greaterThan(color, glm::vec3(1.0f))))
                    errors_.fail(volumePath + ".attenuationColor", "must be in [0, 1]");
            }
            // Beer-Lambert: the colour remains after `distance` metres; a black colour absorbs
            // within a micrometre.
            glass.absorption =
                -glm::log(glm::max(color, glm::vec3(1e-30f))) / static_cast<float>(distance);
            glass.absorption = glm::min(glass.absorption, glm::vec3(1e6f));
        }
        return glass;
    }

    static double number(const tinygltf::Value& object, const char* key, double fallback) {
        if (!object.IsObject() || !object.Has(key) || !object.Get(key).IsNumber())
            return fallback;
        return object.Get(key).GetNumberAsDouble();
    }

    // The coordinates it reads are the material's UvMapping.
    int texture(const GltfTextureRef& ref, bool srgb) {
        const int index = ref.index;
        const std::string& path = ref.path;
        if (index < 0)
            return -1;
        const tinygltf::Texture& source =
            element(model_.textures, index, "textures", path + ".index", errors_);
        const std::string texturePath = indexed("textures", static_cast<std::size_t>(index));
        const tinygltf::Image& image =
            element(model_.images, source.source, "images", texturePath + ".source", errors_);
        const auto key = std::make_pair(source.source, srgb);
        if (const auto found = textures_.find(key); found != textures_.end())
            return found->second;
        const int converted = static_cast<int>(addTexture(
            scene_,
            gltfTexture(image, srgb, indexed("images", static_cast<std::size_t>(source.source)),
                        errors_)));
        textures_.emplace(key, converted);
        return converted;
    }

    const tinygltf::Model& model_;
    GltfErrors errors_;
    bool readCamera_;
    Scene scene_;
    std::optional<CameraNode> cameraNode_;             // the first node in node order with a camera
    std::map<int, std::vector<MotionKey>> animations_; // per animated node
    std::map<std::size_t, PunctualLight> nodeLights_;  // by node index: the file's order
    std::map<int, std::vector<std::uint32_t>> meshes_;
    std::map<int, std::uint32_t> materials_;
    std::map<std::uint32_t, UvMapping> uvMappings_; // per converted material
    std::map<std::pair<int, bool>, int> textures_;
};

} // namespace

GltfScene convertGltfModel(const tinygltf::Model& model, const std::string& file, bool readCamera) {
    return Converter(model, file, readCamera).run();
}

} // namespace glint::scene
