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

constexpr float kFramesPerSecond = 30.0f; // animation time of frame i: i / 30 s

// Without a scene: at the origin, looking down -z from slightly above the horizon.
scene::Camera defaultCamera(const Settings& settings) {
    scene::Camera camera;
    camera.position = glm::vec3(0.0f);
    camera.target = glm::vec3(0.0f, 0.15f, -1.0f);
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.verticalFovDegrees = settings.getFloat("camera.fov");
    return camera;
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

std::vector<const PassRegistration*> enabledPasses(const std::vector<PassRegistration>& registry,
                                                   unsigned kind, const Settings& settings) {
    std::vector<const PassRegistration*> enabled;
    for (const PassRegistration& registration : registry)
        if ((registration.frames & kind) &&
            (!registration.optional || settings.getBool(registration.name)))
            enabled.push_back(&registration);
    return enabled;
}

std::vector<PassDeclaration> declarations(const std::vector<const PassRegistration*>& passes) {
    std::vector<PassDeclaration> result;
    for (const PassRegistration* pass : passes)
        result.push_back({pass->name, &pass->io});
    return result;
}

} // namespace

FrameLoop::FrameLoop(gpu::Context& gpu, vk::Extent2D extent, const Settings& settings,
                     RenderMode mode, const scene::Scene* scene,
                     const std::vector<PassRegistration>& registry)
    : gpu_(gpu)
    , settings_(settings)
    , enabled_(enabledPasses(registry, frameKind(mode, scene != nullptr), settings))
    , scene_(scene ? std::make_unique<GpuScene>(gpu, *scene) : nullptr)
    , camera_(scene ? scene->camera : defaultCamera(settings))
    , resources_{extent,
                 scene_.get(),
                 cameraView(camera_, extent),
                 cameraView(camera_, extent),
                 glm::vec2(0.0f),
                 FrameTargets(gpu, extent, declarations(enabled_)),
                 std::make_unique<gpu::Buffer>(gpu, sizeof(shading::FrameConstants),
                                               vk::BufferUsageFlagBits::eStorageBuffer |
                                                   vk::BufferUsageFlagBits::eTransferDst,
                                               gpu::MemoryUse::DeviceLocal)}
    , jitter_(mode == RenderMode::Hybrid && settings.getBool("taa"))
    , animate_(settings.getBool("camera.animate"))
    , accumulates_(mode == RenderMode::PathTrace) {
    if (mode == RenderMode::PathTrace && !scene_)
        throw InputError("the path tracer needs a scene (--scene)");
    if (const std::string& view = settings.getChoice("debug.view");
        view != "final" && !resources_.targets.written(view))
        throw InputError("debug.view=" + view +
                         ": no pass of this frame writes it (is its pass off?)");
    createPasses();
}

void FrameLoop::createPasses() {
    passes_.clear();
    for (const PassRegistration* registration : enabled_)
        if (auto pass = registration->create(gpu_, resources_, settings_))
            passes_.emplace_back(registration->name, std::move(pass)); // null: nothing to do
}

void FrameLoop::setCamera(const scene::Camera& camera) {
    camera_ = camera;
    resources_.camera = cameraView(camera_, resources_.extent);
    resources_.targets.invalidateHistory();
}

void FrameLoop::resize(vk::Extent2D extent) {
    resources_.extent = extent;
    resources_.camera = cameraView(camera_, extent);
    resources_.targets.resize(gpu_, extent);
    createPasses(); // passes size their own images (depth, accumulation) by the frame
}

void FrameLoop::setScene(const scene::Scene& scene) {
    if (!scene_)
        throw InputError("a frame without a scene cannot take one");
    scene_ = std::make_unique<GpuScene>(gpu_, scene);
    resources_.scene = scene_.get();
    setCamera(scene.camera);
    createPasses(); // passes size their own images by the scene (the GI pass's probe grid)
}

void FrameLoop::beginFrame(vk::CommandBuffer cmd, std::uint64_t frame) {
    resources_.targets.beginFrame();
    const bool fresh = resources_.targets.framesSinceReset() == 0;
    resources_.previousCamera = resources_.camera;
    const glm::vec2 previousJitter = resources_.jitter;
    resources_.previousTime = resources_.time;
    resources_.time = float(frame) / kFramesPerSecond;
    if (scene_ && animate_)
        resources_.camera =
            cameraView(scene::cameraAt(camera_, resources_.time), resources_.extent);
    resources_.jitter = jitter_ ? jitterOf(frame) : glm::vec2(0.0f);
    // A frame that starts its history afresh has no previous camera to move from.
    if (fresh) {
        resources_.previousCamera = resources_.camera;
        resources_.previousTime = resources_.time;
    }
    const shading::FrameConstants constants{
        pinholeCamera(resources_.camera), pinholeCamera(resources_.previousCamera),
        glm::vec4(resources_.jitter, fresh ? resources_.jitter : previousJitter),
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
        if (accumulates_ && options.warmupFrames > 0 && i == options.warmupFrames)
            resources_.targets.invalidateHistory();
        vk::CommandBuffer cmd = *commandBuffers[slot];
        cmd.reset();
        cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
        profiler.beginFrame(cmd, frame);
        beginFrame(cmd, frame);
        counters.beginFrame(cmd, slot);
        PassContext context{gpu_, cmd, resources_, settings_, profiler};
        for (std::uint32_t p = 0; p < passes_.size(); ++p) {
            const auto& [name, pass] = passes_[p];
            counters.beginPass(cmd, slot, p);
            gpu_.beginLabel(cmd, name);
            {
                gpu::GpuProfiler::Scope scope(profiler, cmd, name);
                pass->record(context);
                injection.record(cmd, name);
            }
            gpu_.endLabel(cmd);
            counters.endPass(cmd, slot, p);
        }
        resources_.targets.endFrame();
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
    const vk::Extent2D extent = texture.extent();
    image::Image image(static_cast<int>(extent.width), static_cast<int>(extent.height),
                       {"R", "G", "B", "A"});
    switch (texture.format()) {
    case vk::Format::eR8G8B8A8Unorm:
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            image.pixels[i] = float(std::to_integer<std::uint8_t>(bytes[i])) / 255.0f;
        break;
    case vk::Format::eR32G32B32A32Sfloat:
        std::memcpy(image.pixels.data(), bytes.data(), bytes.size());
        break;
    case vk::Format::eR32G32B32A32Uint: // ids and packed values, as numbers
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            std::uint32_t value;
            std::memcpy(&value, bytes.data() + 4 * i, 4);
            image.pixels[i] = float(value);
        }
        break;
    default:
        throw std::logic_error("readTexture: unsupported format " +
                               vk::to_string(texture.format()));
    }
    return image;
}

image::Image FrameLoop::readOutputImage() {
    const std::string& view = settings_.getChoice("debug.view");
    return view == "final" ? readHdrImage() : *readTarget(view);
}

image::Image FrameLoop::readHdrImage() {
    image::Image image =
        readTexture(resources_.targets.get(kColorTarget)).withChannels({"R", "G", "B"});
    for (const auto& [name, pass] : passes_)
        pass->addOutputChannels(gpu_, image);
    applyInjectedBias(image); // GLINT_INJECT_BIAS test hook
    return image;
}

std::optional<image::Image> FrameLoop::readTarget(const std::string& name) {
    if (!resources_.targets.written(name))
        return std::nullopt;
    return readTexture(resources_.targets.get(name));
}

} // namespace glint
