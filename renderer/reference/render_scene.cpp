#include "reference/render_scene.hpp"

#include "reference/cpu_integrator.hpp"

#include <algorithm>

namespace glint::reference {

RenderScene::RenderScene(const scene::Scene& source)
    : scene(source)
    , triangles(accel::flattenTriangles(source))
    , data(shading::buildSceneData(source, triangles)) {
    accel::SurfaceFilter filter;
    if (std::any_of(source.materials.begin(), source.materials.end(),
                    [](const scene::Material& m) { return m.seeThrough(); }))
        filter = [this](const shading::Ray& ray, std::uint32_t instance, std::uint32_t primitive,
                        glm::vec2 barycentrics) {
            const std::uint32_t triangle = data.instanceFirstTriangle[instance] + primitive;
            return shading::surfacePresent({&data, nullptr}, triangle, barycentrics,
                                           shading::rayBlendSample(ray, triangle));
        };
    embree = std::make_unique<accel::EmbreeScene>(triangles, std::move(filter));
}

} // namespace glint::reference
