#include "reference/path_tracer.hpp"

#include "image/components.hpp"
#include "reference/cpu_integrator.hpp"

#include <atomic>
#include <chrono>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace glint::reference {

image::Image renderReference(const RenderScene& scene, const ReferenceOptions& options,
                             ReferenceStatistics& statistics,
                             const std::function<void(std::uint32_t)>& onPass) {
    const int width = options.width, height = options.height;
    const scene::Camera& camera = scene.scene.camera;
    const glm::vec3 forward = glm::normalize(camera.target - camera.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float tanHalf = std::tan(glm::radians(camera.verticalFovDegrees) * 0.5f);
    const float aspect = float(width) / float(height);
    const shading::CpuSceneView view = viewOf(scene);

    // Welford running mean and M2 per pixel and channel.
    const std::size_t pixels = std::size_t(width) * height;
    std::vector<glm::dvec3> mean(pixels, glm::dvec3(0.0)), m2(pixels, glm::dvec3(0.0));
    using ComponentSums = std::array<glm::dvec3, image::kPathComponents.size()>;
    std::vector<ComponentSums> componentSums(pixels, ComponentSums{});
    std::array<std::vector<glm::dvec3>, 4> quarterSums;
    quarterSums.fill(std::vector<glm::dvec3>(pixels, glm::dvec3(0.0)));
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    std::uint32_t done = 0;
    std::atomic<std::uint64_t> rayTotal{0};
    auto more = [&] {
        return options.timeSeconds > 0.0 ? (done == 0 || elapsed() < options.timeSeconds)
                                         : done < options.spp;
    };
    while (more()) {
        const std::uint32_t sampleIndex = done;
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range2d<int>(0, height, 4, 0, width, 64), [&](auto r) {
                std::uint32_t rays = 0;
                for (int y = r.rows().begin(); y != r.rows().end(); ++y)
                    for (int x = r.cols().begin(); x != r.cols().end(); ++x) {
                        const std::size_t p = std::size_t(y) * width + x;
                        shading::Rng rng = shading::makeRng(static_cast<std::uint32_t>(p),
                                                            sampleIndex, options.seed);
                        const float px = (x + shading::nextFloat(rng)) / width * 2.0f - 1.0f;
                        const float py = (y + shading::nextFloat(rng)) / height * 2.0f - 1.0f;
                        const glm::vec3 direction = glm::normalize(
                            forward + px * tanHalf * aspect * right - py * tanHalf * up);
                        const shading::Ray ray{camera.position, 0.0f, direction,
                                               shading::kDistantLight};
                        const shading::PathRadiance path =
                            shading::traceRadiance(view, ray, rng, options.maxDepth, rays, 0.0f);
                        const glm::dvec3 value(shading::pathTotal(path));
                        ComponentSums& components = componentSums[p];
                        components[0] += glm::dvec3(path.direct);
                        components[1] += glm::dvec3(path.reflections);
                        components[2] += glm::dvec3(path.gi);
                        components[3] += glm::dvec3(path.transmission);
                        const glm::dvec3 delta = value - mean[p];
                        mean[p] += delta / double(sampleIndex + 1);
                        m2[p] += delta * (value - mean[p]);
                        quarterSums[sampleIndex % 4][p] += value;
                    }
                rayTotal += rays;
            });
        });
        ++done;
        if (onPass)
            onPass(done);
    }
    statistics.spp = done;
    statistics.seconds = elapsed();
    statistics.paths = std::uint64_t(done) * pixels;
    statistics.rays = rayTotal.load();

    std::vector<std::string> channels = {"R", "G", "B", "var.R", "var.G", "var.B", "spp"};
    for (std::string_view component : image::kPathComponents)
        for (const std::string& channel : image::componentChannels(component))
            channels.push_back(channel);
    image::Image image(width, height, channels);
    const std::size_t stride = channels.size();
    for (std::size_t p = 0; p < pixels; ++p) {
        const glm::dvec3 variance = done > 1 ? m2[p] / double(done - 1) : glm::dvec3(0.0);
        float* out = &image.pixels[p * stride];
        for (int c = 0; c < 3; ++c) {
            out[c] = static_cast<float>(mean[p][c]);
            out[3 + c] = static_cast<float>(variance[c]);
        }
        out[6] = static_cast<float>(done);
        for (std::size_t k = 0; k < image::kPathComponents.size(); ++k)
            for (int c = 0; c < 3; ++c)
                out[7 + 3 * k + c] = static_cast<float>(componentSums[p][k][c] / done);
    }
    for (std::uint32_t k = 0; k < 4; ++k) {
        // Samples k, k + 4, k + 8, ... below `done`.
        const double count = done > k ? double((done - k + 3) / 4) : 0.0;
        image::Image& quarter = statistics.quarterMeans[k];
        quarter = image::Image(width, height, {"R", "G", "B"});
        for (std::size_t p = 0; p < pixels; ++p)
            for (int c = 0; c < 3; ++c)
                quarter.pixels[p * 3 + c] =
                    count > 0.0 ? static_cast<float>(quarterSums[k][p][c] / count) : 0.0f;
    }
    return image;
}

} // namespace glint::reference
