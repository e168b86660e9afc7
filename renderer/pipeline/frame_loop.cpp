#include "pipeline/frame_loop.hpp"

#include "core/error.hpp"
#include "pipeline/injection.hpp"
#include "shading/sampling.glsl"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace glint {

namespace {

constexpr auto kHdrFormat = vk::Format::eR32G32B32A32Sfloat;

// Without a scene: at the origin, looking down -z from slightly above the horizon.
scene::Camera defaultCamera(const Settings& settings) {
    scene::Camera camera;
    camera.position = glm::vec3(0.0f);
    camera.target = glm::vec3(0.0f, 0.15f, -1.0f);
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.verticalFovDegrees = settings.getFloat("camera.fov");
    return camera;
}

// The camera at `time` seconds along its path (linear between keyframes, clamped at the ends).
scene::Camera cameraAt(scene::Camera camera, float time) {
    const auto& path = camera.path;
    if (path.empty())
        return camera;
    std::size_t next = 0;
    while (next < path.size() && path[next].time < time)
        ++next;
    if (next == 0 || next == path.size()) {
        const scene::CameraKey& end = next == 0 ? path.front() : path.back();
        camera.position = end.position;
        camera.target = end.target;
        return camera;
    }
    const scene::CameraKey& a = path[next - 1];
    const scene::CameraKey& b = path[next];
    const float t = (time - a.time) / std::max(b.time - a.time, 1e-6f);
    camera.position = glm::mix(a.position, b.position, t);
    camera.target = glm::mix(a.target, b.target, t);
    return camera;
}

FrameResources createResources(gpu::Context& gpu, vk::Extent2D extent, const GpuScene* scene,
                               const Settings& settings) {
    using U = vk::ImageUsageFlagBits;
    const CameraView camera =
        cameraView(scene ? scene->scene().camera : defaultCamera(settings), extent);
    return FrameResources{extent,
                          gpu::Texture(gpu, extent, kHdrFormat,
                                       U::eStorage | U::eColorAttachment | U::eTransferSrc |
                                           U::eTransferDst | U::eSampled),
                          scene,
                          camera,
                          camera,
                          glm::vec2(0.0f),
                          {},
                          std::make_unique<gpu::Buffer>(gpu, sizeof(shading::FrameConstants),
                                                        vk::BufferUsageFlagBits::eStorageBuffer |
                                                            vk::BufferUsageFlagBits::eTransferDst,
                                                        gpu::MemoryUse::DeviceLocal)};
}

unsigned frameKind(RenderMode mode, bool hasScene) {
    if (mode == RenderMode::PathTrace)
        return frames::kPathTrace;
    return hasScene ? frames::kHybrid : frames::kTest;
}

// Sub-pixel raster offset of a frame, in pixels: Halton (2, 3) over 16 frames, centred.
glm::vec2 jitterOf(std::uint64_t frame) {
    const auto index = static_cast<std::uint32_t>(frame % 16u) + 1u;
    return glm::vec2(shading::halton(0u, index), shading::halton(1u, index)) - glm::vec2(0.5f);
}

} // namespace

FrameLoop::FrameLoop(gpu::Context& gpu, vk::Extent2D extent, const Settings& settings,
                     RenderMode mode, const scene::Scene* scene)
    : gpu_(gpu)
    , settings_(settings)
    , scene_(scene ? std::make_unique<GpuScene>(gpu, *scene) : nullptr)
    , resources_(createResources(gpu, extent, scene_.get(), settings))
    , jitter_(mode == RenderMode::Hybrid && settings.getBool("taa"))
    , animate_(settings.getBool("camera.animate")) {
    if (mode == RenderMode::PathTrace && !scene_)
        throw InputError("the path tracer needs a scene (--scene)");
    const unsigned kind = frameKind(mode, scene_ != nullptr);
    for (const PassRegistration& registration : passRegistry()) {
        if (!(registration.frames & kind) ||
            (registration.optional && !settings.getBool(registration.name)))
            continue;
        passes_.emplace_back(registration.name, registration.create(gpu, resources_, settings));
    }
}

void FrameLoop::beginFrame(vk::CommandBuffer cmd, std::uint64_t frame) {
    resources_.previousCamera = resources_.camera;
    const glm::vec2 previousJitter = resources_.jitter;
    if (scene_ && animate_)
        resources_.camera =
            cameraView(cameraAt(scene_->scene().camera, float(frame) / 30.0f), resources_.extent);
    resources_.jitter = jitter_ ? jitterOf(frame) : glm::vec2(0.0f);
    if (frame == 0)
        resources_.previousCamera = resources_.camera;
    const shading::FrameConstants constants{
        pinholeCamera(resources_.camera), pinholeCamera(resources_.previousCamera),
        glm::vec4(resources_.jitter, frame == 0 ? resources_.jitter : previousJitter),
        glm::uvec4(static_cast<std::uint32_t>(frame),
                   static_cast<std::uint32_t>(settings_.get("seed")), resources_.extent.width,
                   resources_.extent.height)};
    // The previous frame's passes must be done reading the constants before they change.
    const vk::MemoryBarrier2 before(
        vk::PipelineStageFlagBits2::eAllCommands, vk::AccessFlagBits2::eShaderStorageRead,
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, before));
    cmd.updateBuffer(resources_.frameConstants->handle(), 0, sizeof(constants), &constants);
    const vk::MemoryBarrier2 after(
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite,
        vk::PipelineStageFlagBits2::eAllCommands, vk::AccessFlagBits2::eShaderStorageRead);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, after));
}

FrameLoop::~FrameLoop() = default;

std::vector<std::string> FrameLoop::passNames() const {
    std::vector<std::string> names;
    for (const auto& [name, pass] : passes_)
        names.push_back(name);
    return names;
}

RunTimings FrameLoop::run(const FrameLoopOptions& options) {
    const std::uint32_t inFlight = std::max(1u, options.framesInFlight);
    const std::uint32_t total = options.warmupFrames + options.frames;
    gpu::GpuProfiler profiler(gpu_, inFlight);
    PassCounters counters(gpu_, inFlight, passNames(), scene_.get());
    const WorkInjection injection(gpu_); // GLINT_INJECT_WORK test hook (pipeline/injection.hpp)
    vk::raii::CommandBuffers commandBuffers(
        gpu_.device(), vk::CommandBufferAllocateInfo(*gpu_.commandPool(),
                                                     vk::CommandBufferLevel::ePrimary, inFlight));
    std::vector<vk::raii::Fence> fences;
    for (std::uint32_t i = 0; i < inFlight; ++i)
        fences.emplace_back(gpu_.device(), vk::FenceCreateInfo());
    std::vector<std::optional<std::uint64_t>> pending(inFlight);

    RunTimings timings;
    timings.warmupFrames = options.warmupFrames;
    auto retire = [&](std::uint32_t slot) {
        if (!pending[slot])
            return;
        if (gpu_.device().waitForFences(*fences[slot], VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
            throw std::runtime_error("waiting for a frame's fence failed");
        gpu_.device().resetFences(*fences[slot]);
        timings.frames.push_back(profiler.collect(*pending[slot]));
        timings.counts.push_back(counters.collect(slot));
        pending[slot].reset();
    };

    const auto wallStart = std::chrono::steady_clock::now();
    for (std::uint32_t i = 0; i < total; ++i) {
        const std::uint64_t frame = nextFrame_++;
        const std::uint32_t slot = static_cast<std::uint32_t>(frame % inFlight);
        retire(slot); // waits only for the frame recorded `inFlight` frames ago
        vk::CommandBuffer cmd = *commandBuffers[slot];
        cmd.reset();
        cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
        profiler.beginFrame(cmd, frame);
        beginFrame(cmd, frame);
        counters.beginFrame(cmd, slot);
        PassContext context{gpu_, cmd, resources_, settings_, frame, profiler};
        for (std::uint32_t p = 0; p < passes_.size(); ++p) {
            const auto& [name, pass] = passes_[p];
            counters.beginPass(cmd, slot, p);
            {
                gpu::GpuProfiler::Scope scope(profiler, cmd, name);
                pass->record(context);
                injection.record(cmd, name);
            }
            counters.endPass(cmd, slot, p);
        }
        profiler.endFrame(cmd);
        counters.endFrame(cmd);
        cmd.end();
        gpu_.queue().submit(vk::SubmitInfo({}, {}, cmd), *fences[slot]);
        pending[slot] = frame;
    }
    // Retire the remaining frames in submission order.
    for (std::uint32_t i = 0; i < inFlight; ++i)
        retire(static_cast<std::uint32_t>(nextFrame_ + i) % inFlight);
    timings.wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wallStart)
            .count();
    return timings;
}

image::Image FrameLoop::readTexture(gpu::Texture& texture) {
    const std::vector<std::byte> bytes = gpu::readTexture(gpu_, texture);
    const vk::Extent2D extent = resources_.extent;
    image::Image image(static_cast<int>(extent.width), static_cast<int>(extent.height),
                       {"R", "G", "B", "A"});
    const bool bytesPerChannel = texture.format() == vk::Format::eR8G8B8A8Unorm;
    if (bytesPerChannel) {
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            image.pixels[i] = float(std::to_integer<std::uint8_t>(bytes[i])) / 255.0f;
    } else if (texture.format() == vk::Format::eR32G32B32A32Sfloat) {
        std::memcpy(image.pixels.data(), bytes.data(), bytes.size());
    } else {
        throw std::logic_error("readTexture: unsupported format");
    }
    return image;
}

image::Image FrameLoop::readHdrImage() {
    image::Image image = readTexture(resources_.hdrColor).withChannels({"R", "G", "B"});
    for (const auto& [name, pass] : passes_)
        pass->addOutputChannels(gpu_, image);
    applyInjectedBias(image); // GLINT_INJECT_BIAS test hook
    return image;
}

std::optional<image::Image> FrameLoop::readTarget(const std::string& name) {
    gpu::Texture* texture = resources_.target(name);
    if (!texture)
        return std::nullopt;
    return readTexture(*texture);
}

} // namespace glint
