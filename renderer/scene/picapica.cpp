#include "scene/assembly.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/materials.hpp"
#include "scene/random.hpp"
#include "scene/shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

namespace glint::scene {

namespace {

constexpr std::size_t targetObjects = 150;
constexpr int maxPlacementAttempts = 20000;
constexpr float worldRadius = 12.0f; // objects stand within this distance of the origin
constexpr float gap = 0.05f;         // between the footprints of neighbouring objects

enum class Shape { Box, Sphere, Cylinder }; // unit sizes: 1 m cube, radius 1, radius 1 height 1

std::vector<Material> palette() {
    return {
        metalMaterial("mirror", {0.97f, 0.96f, 0.91f}, 0.0f),
        metalMaterial("polished gold", {1.0f, 0.77f, 0.34f}, 0.12f),
        metalMaterial("brushed copper", {0.95f, 0.64f, 0.54f}, 0.35f),
        metalMaterial("rough aluminium", {0.91f, 0.92f, 0.92f}, 0.7f),
        complexMetalMaterial("satin gold", {0.143f, 0.374f, 1.442f}, {3.983f, 2.385f, 1.603f},
                             0.25f),
        coatedMetalMaterial("red car paint", {0.6f, 0.05f, 0.08f}, 0.4f, 0.02f),
        coatedDiffuseMaterial("red plastic", {0.8f, 0.08f, 0.05f}, 0.05f),
        coatedDiffuseMaterial("blue plastic", {0.05f, 0.2f, 0.8f}, 0.1f),
        coatedDiffuseMaterial("yellow plastic", {0.9f, 0.7f, 0.05f}, 0.25f),
        coatedDiffuseMaterial("white plastic", glm::vec3(0.85f), 0.02f),
        coatedDiffuseMaterial("green rubber", {0.1f, 0.5f, 0.15f}, 0.6f),
        diffuseMaterial("terracotta", {0.7f, 0.35f, 0.22f}),
        diffuseMaterial("matte grey", glm::vec3(0.5f)),
        glassMaterial("clear glass", 0.0f),
        glassMaterial("frosted glass", 0.35f),
        glassMaterial("green glass", 0.0f, 1.5f, {4.0f, 0.5f, 3.0f}),
        glassMaterial("amber glass", 0.02f, 1.5f, {0.3f, 1.5f, 6.0f}),
        translucentMaterial("wax", {0.9f, 0.85f, 0.7f}, 0.5f, 0.3f),
        translucentMaterial("jade", {0.3f, 0.75f, 0.45f}, 0.35f, 0.05f),
        emissiveMaterial("warm light", {8.0f, 5.5f, 3.0f}),
    };
}

class PicapicaBuilder {
public:
    explicit PicapicaBuilder(std::uint32_t seed)
        : random_(seed) {
        scene_.name = "picapica";
        for (Material& material : palette())
            palette_.push_back(addMaterial(scene_, std::move(material)));
    }

    Scene build() {
        const std::uint32_t floor =
            addMaterial(scene_, coatedDiffuseMaterial("floor", {0.45f, 0.43f, 0.4f}, 0.5f));
        addInstance(scene_, addMesh(scene_, makePlane({60.0f, 60.0f}), floor), glm::mat4(1.0f));
        for (int attempt = 0; attempt < maxPlacementAttempts && objects_ < targetObjects; ++attempt)
            tryPlaceGroup();
        animateNearestObjects();
        scene_.camera.position = {0.0f, 3.5f, 16.0f};
        scene_.camera.target = {0.0f, 0.6f, 0.0f};
        scene_.camera.verticalFovDegrees = 55.0f;
        Sun sun;
        sun.direction = glm::normalize(glm::vec3(-0.45f, 0.75f, 0.35f));
        sun.irradiance = {3.0f, 2.8f, 2.5f};
        scene_.sun = sun;
        finishScene(scene_);
        return std::move(scene_);
    }

private:
    // One object on the floor, sometimes with more stacked on it. Every random draw is its own
    // statement: argument evaluation order is unspecified and must not shape the scene.
    void tryPlaceGroup() {
        const float angle = random_.uniform(0.0f, glm::two_pi<float>());
        const float distance = worldRadius * std::sqrt(random_.uniform());
        const float x = distance * std::cos(angle), z = distance * std::sin(angle);
        const float choice = random_.uniform();
        if (choice < 0.4f)
            tryBoxStack(x, z);
        else if (choice < 0.75f)
            trySphere(x, z);
        else
            tryCylinder(x, z);
    }

    void tryBoxStack(float x, float z) {
        const float width = random_.uniform(0.4f, 1.4f);
        const float height = random_.uniform(0.3f, 1.6f);
        const float depth = random_.uniform(0.4f, 1.4f);
        if (!claim(x, z, 0.5f * std::hypot(width, depth)))
            return;
        const int stacked = random_.uniform() < 0.35f ? 1 + static_cast<int>(random_.below(3)) : 0;
        glm::vec3 size(width, height, depth);
        float base = 0.0f;
        for (int level = 0; level <= stacked; ++level) {
            const float yaw = random_.uniform(0.0f, glm::pi<float>());
            if (stacked == 0)
                loneBoxes_.push_back({scene_.instances.size(), {x, 0.5f * size.y, z}, yaw, size});
            addObject(Shape::Box, placement({x, base + 0.5f * size.y, z}, yaw, size));
            base += size.y;
            const float shrink = random_.uniform(0.55f, 0.85f);
            size *= shrink;
        }
    }

    void trySphere(float x, float z) {
        const float radius = random_.uniform(0.25f, 0.9f);
        if (!claim(x, z, radius))
            return;
        floorSpheres_.push_back({scene_.instances.size(), {x, radius, z}, 0.0f, glm::vec3(radius)});
        addObject(Shape::Sphere, placement({x, radius, z}, 0.0f, glm::vec3(radius)));
    }

    void tryCylinder(float x, float z) {
        const float radius = random_.uniform(0.15f, 0.55f);
        const float height = random_.uniform(0.4f, 2.4f);
        if (!claim(x, z, radius))
            return;
        addObject(Shape::Cylinder,
                  placement({x, 0.5f * height, z}, 0.0f, {radius, height, radius}));
        if (random_.uniform() < 0.3f) { // a ball resting on the pillar
            const float ball = radius * random_.uniform(0.6f, 1.0f);
            addObject(Shape::Sphere, placement({x, height + ball, z}, 0.0f, glm::vec3(ball)));
        }
    }

    // The demo's moving agents: the two floor spheres nearest the centre bounce (up 1.5 m and
    // down again every 2 s) and the lone box nearest the centre turns once every 4 s, each
    // within its own footprint, so nothing collides. No random draw: the layout is the same as
    // without motion, and at time 0 every object is where it stands still.
    void animateNearestObjects() {
        const auto nearest = [](std::vector<Placed>& placed, std::size_t count) {
            std::sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) {
                return std::hypot(a.position.x, a.position.z) <
                       std::hypot(b.position.x, b.position.z);
            });
            placed.resize(std::min(placed.size(), count));
            return placed;
        };
        for (const Placed& sphere : nearest(floorSpheres_, 2)) {
            InstanceMotion motion{.outer = glm::translate(glm::mat4(1.0f), sphere.position),
                                  .inner = glm::scale(glm::mat4(1.0f), sphere.size),
                                  .repeat = true};
            for (const auto& [time, height] : {std::pair{0.0f, 0.0f}, {1.0f, 1.5f}, {2.0f, 0.0f}})
                motion.keys.push_back({time, Trs{.translation = {0.0f, height, 0.0f}}});
            scene_.instances[sphere.instance].motion = std::move(motion);
        }
        for (const Placed& box : nearest(loneBoxes_, 1)) {
            InstanceMotion motion{.outer =
                                      glm::rotate(glm::translate(glm::mat4(1.0f), box.position),
                                                  box.yaw, glm::vec3(0.0f, 1.0f, 0.0f)),
                                  .inner = glm::scale(glm::mat4(1.0f), box.size),
                                  .repeat = true};
            for (int quarter = 0; quarter <= 4; ++quarter)
                motion.keys.push_back(
                    {float(quarter), Trs{.rotation = glm::angleAxis(quarter * glm::half_pi<float>(),
                                                                    glm::vec3(0.0f, 1.0f, 0.0f))}});
            scene_.instances[box.instance].motion = std::move(motion);
        }
    }

    // Reserves a circular footprint if it is inside the world and clear of the others.
    bool claim(float x, float z, float radius) {
        if (std::hypot(x, z) + radius > worldRadius)
            return false;
        for (const glm::vec3& other : footprints_)
            if (std::hypot(x - other.x, z - other.y) < radius + other.z + gap)
                return false;
        footprints_.emplace_back(x, z, radius);
        return true;
    }

    // The first objects take the palette in order, so every material appears whatever the seed.
    void addObject(Shape shape, const glm::mat4& transform) {
        const std::uint32_t material =
            objects_ < palette_.size()
                ? palette_[objects_]
                : palette_[random_.below(static_cast<std::uint32_t>(palette_.size()))];
        const auto [entry, isNew] = meshes_.try_emplace({shape, material}, 0);
        if (isNew)
            entry->second = addMesh(scene_, unitShape(shape), material);
        addInstance(scene_, entry->second, transform);
        ++objects_;
    }

    static Mesh unitShape(Shape shape) {
        switch (shape) {
        case Shape::Box:
            return makeBox(glm::vec3(1.0f));
        case Shape::Sphere:
            return makeSphere(1.0f, 48, 24);
        case Shape::Cylinder:
            return makeCylinder(1.0f, 1.0f, 48);
        }
        return {};
    }

    Scene scene_;
    Pcg32 random_;
    std::vector<std::uint32_t> palette_;
    std::map<std::pair<Shape, std::uint32_t>, std::uint32_t> meshes_; // (shape, material) -> mesh
    std::vector<glm::vec3> footprints_;                               // x, z, radius
    struct Placed {
        std::size_t instance;
        glm::vec3 position; // of the centre
        float yaw;
        glm::vec3 size;
    };
    std::vector<Placed> floorSpheres_, loneBoxes_; // candidates for motion
    std::size_t objects_ = 0;
};

} // namespace

Scene makePicapica(std::uint32_t seed) {
    return PicapicaBuilder(seed).build();
}

} // namespace glint::scene
