#pragma once
// The scene model every part of glint shares: the GPU passes, the BVH builder and the Embree
// reference are all built from this. Units: metres, radians unless a name says degrees.
// Materials are layer stacks described as data; how a stack scatters light lives in
// renderer/shading/ (the material code), not here.

#include "scene/motion.hpp"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace glint::scene {

struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;    // per vertex, unit length; same count as positions
    std::vector<glm::vec4> tangents;   // xyz unit tangent, w = +-1 bitangent sign; may be empty
    std::vector<glm::vec2> uvs;        // may be empty
    std::vector<glm::uvec3> triangles; // counter-clockwise front faces
    std::uint32_t material = 0;        // index into Scene::materials
};

struct Instance {
    std::uint32_t mesh = 0;
    glm::mat4 transform{1.0f}; // object to world (at time 0 when the instance moves)
    InstanceMotion motion;     // no keys: static

    bool moves() const { return !motion.keys.empty(); }
    glm::mat4 transformAt(float time) const {
        return moves() ? motion.transformAt(time) : transform;
    }
};

enum class LayerKind {
    DielectricCoat, // a smooth or rough clear coat over what lies below (varnish, lacquer)
    Conductor,      // metal: opaque, terminates the stack
    Diffuse,        // Lambertian base: opaque (or thin-translucent), terminates the stack
    Dielectric,     // transmissive base (glass, water): refracts, terminates the stack
};

struct MaterialLayer {
    LayerKind kind = LayerKind::Diffuse;
    float roughness = 0.5f; // perceptual GGX roughness r in [0,1]; alpha = r * r
    float ior = 1.5f;       // DielectricCoat / Dielectric: index of refraction of the layer
    // Conductor: Fresnel at normal incidence, or a complex IOR (eta, k) when `complexIor`.
    glm::vec3 conductorF0{0.95f, 0.64f, 0.54f};
    bool complexIor = false;
    glm::vec3 conductorEta{0.2f};
    glm::vec3 conductorK{3.0f};
    glm::vec3 albedo{0.8f};    // Diffuse: reflectance
    float translucency = 0.0f; // Diffuse: fraction of diffuse light transmitted (thin sheets)
    // Diffuse: fraction of the base that is instead a conductor with F0 = albedo and this layer's
    // roughness (glTF's metallic parameter; MaterialTextures::metalness multiplies it).
    float metalness = 0.0f;
    float coverage = 1.0f;      // DielectricCoat: fraction of the surface the coat covers
    glm::vec3 absorption{0.0f}; // coat / dielectric medium: absorption coefficient, 1/m
    float thickness = 0.0f;     // coat medium thickness, m (Dielectric: unused, volume)
};

struct TextureImage {
    std::string name;
    int width = 0;
    int height = 0;
    int channels = 0;          // 1..4
    bool srgb = false;         // base colour textures are sRGB-encoded; data is stored decoded
    std::vector<float> texels; // width * height * channels, linear values, row 0 at the top
};

// -1: no texture. Textures multiply the layer's constant parameter (glTF convention).
struct MaterialTextures {
    int baseColor = -1; // multiplies the albedo of the base layer (or F0 of a conductor base)
    int roughness = -1; // green channel, multiplies the roughness of every layer but a clearcoat
    int metalness = -1; // blue channel, multiplies the base layer's metalness
    int normal = -1;    // tangent-space normal map: texel = n * 0.5 + 0.5, y along the bitangent
    int emission = -1;  // rgb, multiplies the material's emission
    int clearcoat = -1; // red channel, multiplies the clearcoat's coverage
    int clearcoatRoughness = -1; // green channel, multiplies the clearcoat's roughness
    float normalScale = 1.0f;
};

// The texture slots by their scene-file names, for code that treats every slot alike.
inline constexpr std::array<std::pair<const char*, int MaterialTextures::*>, 7> kTextureSlots{{
    {"base_color", &MaterialTextures::baseColor},
    {"roughness", &MaterialTextures::roughness},
    {"metalness", &MaterialTextures::metalness},
    {"normal", &MaterialTextures::normal},
    {"emission", &MaterialTextures::emission},
    {"clearcoat", &MaterialTextures::clearcoat},
    {"clearcoat_roughness", &MaterialTextures::clearcoatRoughness},
}};

struct Material {
    std::string name;
    std::vector<MaterialLayer> layers; // top to bottom; the last is a base (Conductor/Diffuse/
                                       // Dielectric)
    glm::vec3 emission{0.0f};          // emitted radiance; > 0 makes the mesh an area light
    MaterialTextures textures;
    bool doubleSided = true;
    // The top layer is glTF's clearcoat (KHR_materials_clearcoat), a coat of its own: the
    // clearcoat textures scale it and the roughness texture leaves it alone.
    bool clearcoat = false;
    // Alpha (glTF's alphaMode), over `alpha` times the base colour texture's alpha, for every
    // ray and raster pass alike. A mask (alphaCutoff > 0): there is no surface where alpha is
    // below the cutoff. Blend: the surface is there for a fraction alpha of the rays and pixels
    // that reach it (stochastic transparency: a thin sheet letting 1 - alpha through unbent).
    float alphaCutoff = 0.0f;
    bool alphaBlend = false;
    float alpha = 1.0f;

    bool masked() const { return alphaCutoff > 0.0f; }
    bool seeThrough() const { return masked() || alphaBlend; } // some rays pass through it
};

struct CameraKey {
    float time = 0.0f; // seconds
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f, 0.0f, -1.0f};
};

struct Camera {
    glm::vec3 position{0.0f, 1.0f, 5.0f};
    glm::vec3 target{0.0f, 1.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float verticalFovDegrees = 45.0f;
    std::vector<CameraKey> path; // optional keyframes, sorted by time; empty: static camera
};

struct Sun {
    glm::vec3 direction{0.3f, 0.8f, 0.5f}; // unit vector from the scene towards the sun
    float angularRadiusDegrees = 0.27f;
    glm::vec3 irradiance{3.0f}; // W/m^2 per channel on a surface facing the sun
};

enum class LightKind { Point, Spot, Directional };

// A light without extent (glTF's KHR_lights_punctual), in the units of material emission:
// point and spot lights give radiant intensity, so a surface at distance d facing one receives
// intensity / d^2 as irradiance; a directional light gives `intensity` as irradiance everywhere.
struct PunctualLight {
    std::string name;
    LightKind kind = LightKind::Point;
    glm::vec3 position{0.0f};               // point, spot
    glm::vec3 direction{0.0f, -1.0f, 0.0f}; // spot, directional: unit, the way the light travels
    glm::vec3 intensity{1.0f};              // per channel
    float range = 0.0f; // point, spot: the light fades to nothing there (glTF's window); 0: none
    float innerConeDegrees = 0.0f;  // spot: full intensity within this angle of `direction`
    float outerConeDegrees = 45.0f; // spot: none beyond it
};

enum class EnvironmentKind { Constant, GradientSky };

// GradientSky is shading/sky.glsl's model (horizon-to-zenith blend, constant ground colour).
struct Environment {
    EnvironmentKind kind = EnvironmentKind::GradientSky;
    glm::vec3 constant{1.0f};
    glm::vec3 zenith{0.25f, 0.45f, 0.9f};
    glm::vec3 horizon{0.85f, 0.9f, 1.0f};
    glm::vec3 ground{0.3f, 0.27f, 0.25f};
};

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    float extent() const { return glm::length(max - min); } // diagonal length
};

struct Scene {
    std::string name;
    std::vector<Mesh> meshes;
    std::vector<Instance> instances;
    std::vector<Material> materials;
    std::vector<TextureImage> textures;
    Camera camera;
    std::optional<Sun> sun;
    std::vector<PunctualLight> lights;
    Environment environment;

    std::size_t triangleCount() const; // over instances
    Bounds worldBounds() const;
    bool hasMotion() const; // any instance moves
};

// The camera at `time` seconds along its path (linear between keyframes, held at the ends).
Camera cameraAt(Camera camera, float time);

// A still copy of `scene` at `time`: every instance at its pose then, the camera at its place
// on its path then; no motion left.
Scene posedAt(const Scene& scene, float time);

} // namespace glint::scene
