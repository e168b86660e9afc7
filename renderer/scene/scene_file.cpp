#include "scene/scene_file.hpp"

#include "core/error.hpp"
#include "image/color.hpp"
#include "image/image_io.hpp"
#include "scene/assembly.hpp"
#include "scene/gltf_import.hpp"
#include "scene/json_reader.hpp"
#include "scene/mesh_tools.hpp"
#include "scene/shapes.hpp"
#include "scene/source_file.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>

namespace glint::scene {

namespace fs = std::filesystem;

namespace {

constexpr float maxIor = 4.0f;
constexpr std::uint32_t maxTextureSize = 16384;

// Names defined by one array of the file ("materials", "textures", "meshes") and their indices.
class NameTable {
public:
    explicit NameTable(std::string collection)
        : collection_(std::move(collection)) {}

    void define(const JsonNode& name, std::size_t index) {
        const auto [entry, isNew] = indices_.try_emplace(name.string(), index);
        if (!isNew)
            name.fail("the name '" + name.string() + "' is already used by " + collection_ + "[" +
                      std::to_string(entry->second) + "]");
    }

    std::size_t find(const JsonNode& reference) const {
        const std::string name = reference.string();
        if (const auto found = indices_.find(name); found != indices_.end())
            return found->second;
        std::string known;
        for (const auto& entry : indices_)
            known += (known.empty() ? "" : ", ") + entry.first;
        reference.fail("no entry of " + collection_ + " is named '" + name + "'" +
                       (known.empty() ? " (there are none)" : " (defined: " + known + ")"));
    }

private:
    std::string collection_;
    std::map<std::string, std::size_t> indices_;
};

// Normals and directions of unit length to float rounding are kept as written (normalising again
// can move them by an ulp), so that a scene written by scene_writer.hpp loads back with the same
// content hash.
bool isUnitLength(const glm::vec3& v) {
    return std::abs(glm::length(v) - 1.0f) <= 1e-6f;
}

fs::path resolve(const JsonNode& reference, const fs::path& baseDirectory) {
    const fs::path file = baseDirectory / reference.string();
    if (const std::string problem = fileProblem(file); !problem.empty())
        reference.fail("referenced file '" + file.string() + "' " + problem);
    return file;
}

// Wraps problems inside a referenced file with the place that references it.
template <typename Load> auto loadReferenced(const JsonNode& reference, Load&& load) {
    try {
        return load();
    } catch (const InputError& e) {
        reference.fail(e.what());
    }
}

class SceneFileReader {
public:
    SceneFileReader(const nlohmann::json& document, const fs::path& path)
        : root_(document, path.string())
        , baseDirectory_(path.parent_path()) {
        scene_.name = path.stem().string();
    }

    Scene read() {
        JsonObject top(root_);
        if (const auto name = top.optional("name"))
            scene_.name = name->string();
        if (const auto textures = top.optional("textures"))
            for (const JsonNode& texture : textures->elements())
                readTexture(texture);
        // Optional: instances that place glTF files bring their own materials.
        if (const auto materials = top.optional("materials"))
            for (const JsonNode& material : materials->elements(1))
                readMaterial(material);
        if (const auto meshes = top.optional("meshes"))
            for (const JsonNode& mesh : meshes->elements())
                readMesh(mesh);
        for (const JsonNode& instance : top.required("instances").elements(1))
            readInstance(instance);
        if (const auto environment = top.optional("environment"))
            scene_.environment = readEnvironment(*environment);
        if (const auto sun = top.optional("sun"))
            scene_.sun = readSun(*sun);
        if (const auto lights = top.optional("lights"))
            for (const JsonNode& light : lights->elements())
                scene_.lights.push_back(readLight(light));
        if (const auto camera = top.optional("camera"))
            scene_.camera = readCamera(*camera);
        else
            scene_.camera = cameraFraming(scene_.worldBounds());
        top.finish();
        finishScene(scene_);
        return std::move(scene_);
    }

private:
    void readTexture(const JsonNode& node) {
        JsonObject object(node);
        const JsonNode name = object.required("name");
        textureNames_.define(name, scene_.textures.size());
        const bool srgb = object.boolean("srgb", false);
        if (object.has("texels")) {
            scene_.textures.push_back(inlineTexture(object, name.string(), srgb));
            object.finish();
            return;
        }
        const JsonNode fileReference = object.required("file");
        object.finish();
        const fs::path file = resolve(fileReference, baseDirectory_);
        const image::Image image =
            loadReferenced(fileReference, [&file] { return image::readImage(file); });
        if (image.channelCount() < 1 || image.pixelCount() == 0)
            fileReference.fail("the image '" + file.string() + "' has no texels");
        scene_.textures.push_back(textureFromImage(image, name.string(), srgb));
    }

    // Texels written out by the scene writer: linear values as stored in memory, so `srgb` only
    // records where they came from.
    static TextureImage inlineTexture(JsonObject& object, std::string name, bool srgb) {
        TextureImage texture{std::move(name), 0, 0, 0, srgb, {}};
        texture.width = static_cast<int>(object.required("width").integer(1, maxTextureSize));
        texture.height = static_cast<int>(object.required("height").integer(1, maxTextureSize));
        texture.channels = static_cast<int>(object.required("channels").integer(1, 4));
        texture.texels = object.required("texels").numbers(
            static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height) *
            static_cast<std::size_t>(texture.channels));
        return texture;
    }

    // One or two channels are grey (and alpha) and are widened to RGB(A), so that any image works
    // in any slot; sRGB colour channels are decoded to linear.
    static TextureImage textureFromImage(const image::Image& decoded, std::string name, bool srgb) {
        const int sourceChannels = std::min(decoded.channelCount(), 4);
        const int channels = sourceChannels <= 2 ? sourceChannels + 2 : sourceChannels;
        const bool hasAlpha = channels == 4;
        TextureImage texture{std::move(name), decoded.width, decoded.height, channels, srgb, {}};
        texture.texels.reserve(decoded.pixelCount() * static_cast<std::size_t>(channels));
        for (int y = 0; y < decoded.height; ++y)
            for (int x = 0; x < decoded.width; ++x)
                for (int c = 0; c < channels; ++c) {
                    const bool isAlpha = hasAlpha && c == 3;
                    const int source = sourceChannels <= 2 ? (isAlpha ? 1 : 0) : c;
                    const float v = decoded.at(x, y, source);
                    texture.texels.push_back(srgb && !isAlpha ? image::srgbToLinear(v) : v);
                }
        return texture;
    }

    void readMaterial(const JsonNode& node) {
        JsonObject object(node);
        Material material;
        const JsonNode name = object.required("name");
        materialNames_.define(name, scene_.materials.size());
        material.name = name.string();
        const JsonNode layers = object.required("layers");
        for (const JsonNode& layer : layers.elements(1))
            material.layers.push_back(readLayer(layer));
        for (std::size_t i = 0; i + 1 < material.layers.size(); ++i)
            if (material.layers[i].kind != LayerKind::DielectricCoat)
                layers.elements()[i].fail("only the last layer may be a base (conductor, diffuse "
                                          "or dielectric); layers above it must be coats");
        if (material.layers.back().kind == LayerKind::DielectricCoat)
            layers.elements().back().fail(
                "the last layer must be a base (conductor, diffuse or dielectric), not a coat");
        material.emission = object.vec3("emission", 0.0f, noLimit, glm::vec3(0.0f));
        material.doubleSided = object.boolean("double_sided", true);
        material.alphaCutoff = object.number("alpha_cutoff", 0.0f, 1.0f, 0.0f);
        material.alphaBlend = object.boolean("alpha_blend", false);
        if (material.alphaBlend && material.masked())
            object.required("alpha_blend")
                .fail("a material is either alpha-blended or masked "
                      "by alpha_cutoff, not both");
        material.alpha = object.number("alpha", 0.0f, 1.0f, 1.0f);
        material.clearcoat = object.boolean("clearcoat", false);
        if (material.clearcoat && material.layers.size() < 2)
            object.required("clearcoat")
                .fail("a clearcoat is the top layer of a stack: the "
                      "material needs a coat above its base");
        if (const auto textures = object.optional("textures")) {
            material.textures = readMaterialTextures(*textures);
            if (!material.clearcoat &&
                (material.textures.clearcoat >= 0 || material.textures.clearcoatRoughness >= 0))
                textures->fail("clearcoat textures need \"clearcoat\": true on the material");
        }
        object.finish();
        scene_.materials.push_back(std::move(material));
    }

    MaterialTextures readMaterialTextures(const JsonNode& node) const {
        JsonObject object(node);
        MaterialTextures textures;
        const auto slot = [&](std::string_view key, int& index) {
            if (const auto name = object.optional(key))
                index = static_cast<int>(textureNames_.find(*name));
        };
        for (const auto& [key, member] : kTextureSlots)
            slot(key, textures.*member);
        textures.normalScale = object.number("normal_scale", 0.0f, 10.0f, 1.0f);
        object.finish();
        return textures;
    }

    static MaterialLayer readLayer(const JsonNode& node) {
        JsonObject object(node);
        const JsonNode kindNode = object.required("kind");
        const std::string kind = kindNode.string();
        MaterialLayer layer;
        layer.roughness = object.number("roughness", 0.0f, 1.0f, layer.roughness);
        if (kind == "coat") {
            layer.kind = LayerKind::DielectricCoat;
            layer.ior = object.number("ior", 1.0f, maxIor, layer.ior);
            layer.absorption = object.vec3("absorption", 0.0f, noLimit, layer.absorption);
            layer.thickness = object.number("thickness", 0.0f, 1.0f, layer.thickness);
            layer.coverage = object.number("coverage", 0.0f, 1.0f, layer.coverage);
        } else if (kind == "conductor") {
            layer.kind = LayerKind::Conductor;
            readConductor(object, layer);
        } else if (kind == "diffuse") {
            layer.kind = LayerKind::Diffuse;
            layer.albedo = object.vec3("albedo", 0.0f, 1.0f, layer.albedo);
            layer.translucency = object.number("translucency", 0.0f, 1.0f, layer.translucency);
            layer.metalness = object.number("metalness", 0.0f, 1.0f, layer.metalness);
        } else if (kind == "dielectric") {
            layer.kind = LayerKind::Dielectric;
            layer.ior = object.number("ior", 1.0f, maxIor, layer.ior);
            layer.absorption = object.vec3("absorption", 0.0f, noLimit, layer.absorption);
        } else {
            kindNode.fail("unknown layer kind '" + kind +
                          "' (allowed: coat, conductor, diffuse, dielectric)");
        }
        object.finish();
        return layer;
    }

    // Either "f0", or the complex index of refraction "eta" and "k".
    static void readConductor(JsonObject& object, MaterialLayer& layer) {
        const auto f0 = object.optional("f0");
        const auto eta = object.optional("eta");
        const auto k = object.optional("k");
        if (f0 && (eta || k))
            object.node().fail("give either 'f0' or 'eta' and 'k', not both");
        if (eta.has_value() != k.has_value())
            object.node().fail("'eta' and 'k' go together; one of them is missing");
        if (f0)
            layer.conductorF0 = f0->vec3(0.0f, 1.0f);
        if (eta) {
            // F0 is unused with a complex index; 1, as the scene generators set it, so that a
            // generated scene written to a file keeps its content hash.
            layer.conductorF0 = glm::vec3(1.0f);
            layer.complexIor = true;
            layer.conductorEta = eta->positiveVec3();
            layer.conductorK = k->vec3(0.0f, noLimit);
        }
    }

    void readMesh(const JsonNode& node) {
        JsonObject object(node);
        const JsonNode name = object.required("name");
        meshNames_.define(name, scene_.meshes.size());
        const auto material =
            static_cast<std::uint32_t>(materialNames_.find(object.required("material")));
        std::optional<Mesh> mesh;
        const auto shape = [&](std::string_view key, auto&& make) {
            if (const auto parameters = object.optional(key)) {
                if (mesh)
                    parameters->fail("a mesh has exactly one of box, sphere, cylinder, plane, "
                                     "inline");
                JsonObject fields(*parameters);
                mesh = make(fields);
                fields.finish();
            }
        };
        shape("box", [](JsonObject& f) { return makeBox(f.required("size").positiveVec3()); });
        shape("sphere", [](JsonObject& f) {
            const float radius = f.required("radius").positive();
            return makeSphere(radius, segments(f, "segments", 64, minSegments, maxSegments),
                              segments(f, "rings", 32, minRings, maxRings));
        });
        shape("cylinder", [](JsonObject& f) {
            const float radius = f.required("radius").positive();
            const float height = f.required("height").positive();
            return makeCylinder(radius, height,
                                segments(f, "segments", 64, minSegments, maxSegments));
        });
        shape("plane", [](JsonObject& f) {
            const std::vector<JsonNode> sides = f.required("size").tuple(2, "numbers");
            return makePlane({sides[0].positive(), sides[1].positive()},
                             f.number("uv_repeat", 1e-3f, 1e4f, 1.0f));
        });
        shape("inline", [](JsonObject& f) { return inlineMesh(f); });
        if (!mesh)
            node.fail("a mesh needs one of box, sphere, cylinder, plane, inline");
        object.finish();
        if (mesh->uvs.empty() && isTextured(scene_.materials[material]))
            node.fail("material '" + scene_.materials[material].name +
                      "' is textured, but the mesh has no uvs");
        mesh->name = name.string();
        addMesh(scene_, std::move(*mesh), material);
    }

    static std::uint32_t segments(JsonObject& object, std::string_view key, std::uint32_t fallback,
                                  std::uint32_t min, std::uint32_t max) {
        const auto value = object.optional(key);
        return value ? value->integer(min, max) : fallback;
    }

    static Mesh inlineMesh(JsonObject& object) {
        Mesh mesh;
        mesh.positions = object.required("positions").vec3Array();
        mesh.triangles = object.required("triangles").uvec3Array();
        if (const auto normals = object.optional("normals"))
            mesh.normals = normals->vec3Array();
        if (const auto uvs = object.optional("uvs"))
            mesh.uvs = uvs->vec2Array();
        if (const std::string problem = meshProblem(mesh); !problem.empty())
            object.node().fail(problem);
        if (mesh.normals.empty())
            generateFlatNormals(mesh);
        else if (!std::all_of(mesh.normals.begin(), mesh.normals.end(), isUnitLength))
            repairNormals(mesh);
        return mesh;
    }

    void readInstance(const JsonNode& node) {
        JsonObject object(node);
        const glm::mat4 transform = readTransform(object);
        const auto mesh = object.optional("mesh");
        const auto gltf = object.optional("gltf");
        const auto motionNode = object.optional("motion");
        if (mesh.has_value() == gltf.has_value())
            node.fail("an instance has exactly one of 'mesh' and 'gltf'");
        const std::optional<JsonNode> withLights = gltf ? object.optional("lights") : std::nullopt;
        object.finish();
        // A moving instance animates its placement's frame; what it places sits inside it. A
        // glTF file's own animation moves its nodes inside the placement.
        const auto place = [&](std::uint32_t meshIndex, const glm::mat4& inner,
                               const InstanceMotion& included = {}) {
            if (!included.keys.empty()) {
                if (motionNode)
                    motionNode->fail("the glTF file animates its nodes itself (nested motion is "
                                     "not supported)");
                InstanceMotion motion = included;
                motion.outer = transform * motion.outer;
                scene_.instances.push_back({meshIndex, motion.transformAt(0.0f), motion});
                return;
            }
            if (!motionNode) {
                addInstance(scene_, meshIndex, transform * inner);
                return;
            }
            InstanceMotion motion = readMotion(*motionNode);
            const Material& material = scene_.materials[scene_.meshes[meshIndex].material];
            const bool rescaled =
                std::any_of(motion.keys.begin(), motion.keys.end(), [&](const MotionKey& key) {
                    return key.pose.scale != motion.keys.front().pose.scale;
                });
            if (rescaled && glm::any(glm::greaterThan(material.emission, glm::vec3(0.0f))))
                motionNode->fail("an emissive instance cannot change its scale (the area of its "
                                 "light is fixed)");
            motion.outer = transform;
            motion.inner = inner * motion.inner;
            scene_.instances.push_back({meshIndex, motion.transformAt(0.0f), std::move(motion)});
        };
        if (mesh) {
            place(static_cast<std::uint32_t>(meshNames_.find(*mesh)), glm::mat4(1.0f));
            return;
        }
        const fs::path file = resolve(*gltf, baseDirectory_);
        std::error_code error; // on failure the path as written identifies the file
        const fs::path canonical = fs::weakly_canonical(file, error);
        const std::string key = (error ? file : canonical).string();
        auto included = gltfIncludes_.find(key);
        if (included == gltfIncludes_.end()) {
            // Each glTF file is imported once; further instances reuse its meshes.
            Scene part = loadReferenced(*gltf, [&file] { return importGltf(file); });
            const std::uint32_t meshBase = appendAssets(scene_, part);
            included = gltfIncludes_
                           .emplace(key, GltfInclude{std::move(part.instances),
                                                     std::move(part.lights), meshBase})
                           .first;
        }
        // The file's lights come along unless the include says "lights": false.
        if (!included->second.lights.empty() && (!withLights || withLights->boolean())) {
            if (motionNode)
                motionNode->fail("the glTF file has lights, which cannot move; place it with "
                                 "\"lights\": false or without motion");
            for (PunctualLight light : included->second.lights) {
                light.position = glm::vec3(transform * glm::vec4(light.position, 1.0f));
                light.direction = glm::normalize(glm::mat3(transform) * light.direction);
                scene_.lights.push_back(std::move(light));
            }
        }
        for (const Instance& instance : included->second.instances)
            place(instance.mesh + included->second.meshBase, instance.transform, instance.motion);
    }

    // "matrix" (16 numbers, column-major), or translate * rotate * scale.
    static glm::mat4 readTransform(JsonObject& object) {
        const auto matrix = object.optional("matrix");
        const auto translate = object.optional("translate");
        const auto rotate = object.optional("rotate");
        const auto scale = object.optional("scale");
        if (matrix) {
            if (translate || rotate || scale)
                matrix->fail("give either 'matrix' or translate/rotate/scale, not both");
            return readMatrix(*matrix);
        }
        glm::mat4 transform(1.0f);
        if (translate)
            transform = glm::translate(transform, translate->vec3());
        if (rotate) {
            const auto [axis, radians] = readRotation(*rotate);
            transform = glm::rotate(transform, radians, axis);
        }
        if (scale)
            transform = glm::scale(transform, readScale(*scale));
        return transform;
    }

    static glm::mat4 readMatrix(const JsonNode& node) {
        const std::vector<float> values = node.numbers(16);
        return glm::make_mat4(values.data());
    }

    // {"axis": [x, y, z], "degrees": d}: the unit axis and the angle in radians.
    static std::pair<glm::vec3, float> readRotation(const JsonNode& node) {
        JsonObject fields(node);
        const JsonNode axisNode = fields.required("axis");
        const glm::vec3 axis = axisNode.vec3();
        if (!(glm::length(axis) > 0.0f))
            axisNode.fail("the rotation axis has zero length");
        const float degrees = fields.required("degrees").number();
        fields.finish();
        return {glm::normalize(axis), glm::radians(degrees)};
    }

    static glm::vec3 readScale(const JsonNode& node) {
        return node.json().is_array() ? node.positiveVec3() : glm::vec3(node.positive());
    }

    // {"keys": [{"time": s, "translate", "rotate", "scale"}, ...], "repeat": bool,
    //  "object": matrix}: key poses inside the instance's placement, in time order.
    static InstanceMotion readMotion(const JsonNode& node) {
        JsonObject object(node);
        InstanceMotion motion;
        for (const JsonNode& keyNode : object.required("keys").elements(1)) {
            JsonObject fields(keyNode);
            MotionKey key;
            const JsonNode time = fields.required("time");
            key.time = time.number(0.0f, noLimit);
            if (!motion.keys.empty() && key.time < motion.keys.back().time)
                time.fail("key times must not decrease");
            if (const auto translate = fields.optional("translate"))
                key.pose.translation = translate->vec3();
            if (const auto rotate = fields.optional("rotate")) {
                const auto [axis, radians] = readRotation(*rotate);
                key.pose.rotation = glm::angleAxis(radians, axis);
            }
            if (const auto scale = fields.optional("scale"))
                key.pose.scale = readScale(*scale);
            fields.finish();
            motion.keys.push_back(key);
        }
        motion.repeat = object.boolean("repeat", false);
        if (const auto inner = object.optional("object"))
            motion.inner = readMatrix(*inner);
        object.finish();
        return motion;
    }

    static Environment readEnvironment(const JsonNode& node) {
        JsonObject object(node);
        Environment environment;
        const JsonNode kindNode = object.required("kind");
        const std::string kind = kindNode.string();
        if (kind == "sky") {
            environment.kind = EnvironmentKind::GradientSky;
            environment.zenith = object.vec3("zenith", 0.0f, noLimit, environment.zenith);
            environment.horizon = object.vec3("horizon", 0.0f, noLimit, environment.horizon);
            environment.ground = object.vec3("ground", 0.0f, noLimit, environment.ground);
        } else if (kind == "constant") {
            environment.kind = EnvironmentKind::Constant;
            environment.constant = object.vec3("color", 0.0f, noLimit, environment.constant);
        } else {
            kindNode.fail("unknown environment kind '" + kind + "' (allowed: sky, constant)");
        }
        object.finish();
        return environment;
    }

    static Sun readSun(const JsonNode& node) {
        JsonObject object(node);
        Sun sun;
        sun.direction = object.required("direction").direction();
        sun.angularRadiusDegrees =
            object.number("angular_radius_degrees", 0.0f, 45.0f, sun.angularRadiusDegrees);
        sun.irradiance = object.vec3("irradiance", 0.0f, noLimit, sun.irradiance);
        object.finish();
        return sun;
    }

    static PunctualLight readLight(const JsonNode& node) {
        JsonObject object(node);
        PunctualLight light;
        const JsonNode typeNode = object.required("type");
        const std::string type = typeNode.string();
        if (type == "point")
            light.kind = LightKind::Point;
        else if (type == "spot")
            light.kind = LightKind::Spot;
        else if (type == "directional")
            light.kind = LightKind::Directional;
        else
            typeNode.fail("unknown light type '" + type + "' (allowed: point, spot, directional)");
        if (const auto name = object.optional("name"))
            light.name = name->string();
        light.intensity = object.required("intensity").vec3(0.0f, noLimit);
        if (light.kind != LightKind::Directional) {
            light.position = object.required("position").vec3();
            if (const auto range = object.optional("range"))
                light.range = range->positive();
        }
        if (light.kind != LightKind::Point)
            light.direction = object.required("direction").direction();
        if (light.kind == LightKind::Spot) {
            const JsonNode outer = object.required("outer_cone_degrees");
            light.outerConeDegrees = outer.number(0.0f, 90.0f);
            if (light.outerConeDegrees <= 0.0f)
                outer.fail("the cone must be wider than 0 degrees");
            if (const auto inner = object.optional("inner_cone_degrees")) {
                light.innerConeDegrees = inner->number(0.0f, 90.0f);
                if (light.innerConeDegrees >= light.outerConeDegrees)
                    inner->fail("must be less than outer_cone_degrees");
            }
        }
        object.finish();
        return light;
    }

    static Camera readCamera(const JsonNode& node) {
        JsonObject object(node);
        Camera camera;
        camera.position = object.required("position").vec3();
        const JsonNode target = object.required("target");
        camera.target = target.vec3();
        const auto up = object.optional("up");
        if (up)
            camera.up = up->direction();
        camera.verticalFovDegrees = object.number("fov_degrees", 1.0f, 179.0f, 45.0f);
        const glm::vec3 view = camera.target - camera.position;
        if (!(glm::length(view) > 0.0f))
            target.fail("the target equals the position");
        if (!(glm::length(glm::cross(glm::normalize(view), camera.up)) > 1e-4f))
            (up ? *up : node).fail("the up vector is parallel to the viewing direction");
        if (const auto path = object.optional("path"))
            camera.path = readCameraPath(*path);
        object.finish();
        return camera;
    }

    static std::vector<CameraKey> readCameraPath(const JsonNode& node) {
        std::vector<CameraKey> keys;
        for (const JsonNode& keyNode : node.elements(1)) {
            JsonObject object(keyNode);
            CameraKey key;
            const JsonNode time = object.required("time");
            key.time = time.number(0.0f, noLimit);
            if (!keys.empty() && !(key.time > keys.back().time))
                time.fail("key times must increase strictly");
            key.position = object.required("position").vec3();
            key.target = object.required("target").vec3();
            if (!(glm::length(key.target - key.position) > 0.0f))
                keyNode.fail("the target equals the position");
            object.finish();
            keys.push_back(key);
        }
        return keys;
    }

    struct GltfInclude {
        std::vector<Instance> instances; // as imported, before placement
        std::vector<PunctualLight> lights;
        std::uint32_t meshBase = 0; // index of the file's first mesh in the scene
    };

    JsonNode root_;
    fs::path baseDirectory_;
    Scene scene_;
    NameTable textureNames_{"textures"}, materialNames_{"materials"}, meshNames_{"meshes"};
    std::map<std::string, GltfInclude> gltfIncludes_;
};

} // namespace

Scene loadSceneFile(const fs::path& path) {
    const std::vector<std::uint8_t> bytes = readFileBytes(path);
    return parseSceneFile({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, path);
}

Scene parseSceneFile(std::string_view text, const fs::path& path) {
    const nlohmann::json document = parseJson(text, path.string());
    return SceneFileReader(document, path).read();
}

} // namespace glint::scene
