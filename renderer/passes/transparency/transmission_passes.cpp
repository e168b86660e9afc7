#include "passes/transparency/transmission_passes.hpp"

#include "passes/common/component_channels.hpp"
#include "passes/denoise/signal_denoiser.hpp"
#include "passes/transparency/transmission_composite.comp.h"
#include "passes/transparency/transmission_select.comp.h"
#include "passes/transparency/transmission_trace.comp.h"
#include "pipeline/compute_stage.hpp"
#include "pipeline/gpu_scene.hpp"

namespace glint {

namespace {

constexpr auto kFormat = vk::Format::eR32G32B32A32Sfloat;

// Which materials a pass renders the transmission of.
enum class Transmitter { Glass, Translucent };

std::string rawTarget(const std::string& pass) {
    return pass + ".raw";
}
std::string resultTarget(const std::string& pass) {
    return pass + ".result";
}

class TransmissionPass : public Pass {
public:
    TransmissionPass(gpu::Context& gpu, const FrameResources& resources, const Settings& settings,
                     const std::string& name, Transmitter transmitter, std::uint32_t stream)
        : targets_(&resources.targets)
        , name_(name)
        , tracing_(std::uint32_t(settings.getInt(name + ".depth")), stream, 0u, 0u)
        , present_(transmitter == Transmitter::Glass ? resources.scene->hasGlass()
                                                     : resources.scene->hasTranslucent())
        , pixels_(gpu, resources.extent)
        , select_(gpu, passes_transparency_transmission_select_comp,
                  {"gbuffer.visibility", rawTarget(name)},
                  {.specialization = {transmitter == Transmitter::Glass ? 1u : 0u},
                   .ownBuffers = 1,
                   .scene = resources.scene})
        , trace_(
              gpu, passes_transparency_transmission_trace_comp,
              {"gbuffer.visibility", rawTarget(name)},
              {.pushConstantBytes = sizeof(glm::uvec4), .ownBuffers = 1, .scene = resources.scene})
        , denoiser_(gpu, settings, name, rawTarget(name), resultTarget(name), 1)
        , composite_(gpu, passes_transparency_transmission_composite_comp,
                     {resultTarget(name), kColorTarget}) {}

    void record(PassContext& context) override {
        // A scene without the pass's materials has nothing to trace: its first frame clears the
        // raw signal (select writes 0 everywhere) and, through the denoiser, the result; later
        // frames would only denoise and add those zeros again, so they record nothing.
        if (!present_ && cleared_)
            return;
        {
            // Only the pixels of the pass's materials are traced.
            auto scope = context.subScope("trace");
            pixels_.reset(context.cmd);
            select_.dispatch(context, context.resources.extent, {pixels_.buffer()});
            pixels_.finish(context.cmd);
            if (present_)
                trace_.dispatchOverList(context, tracing_, pixels_);
            cleared_ = true;
        }
        denoiser_.record(context);
        auto scope = context.subScope("composite");
        composite_.dispatch(context, context.resources.extent);
    }

    void addOutputChannels(gpu::Context& gpu, image::Image& image) override {
        appendComponentChannels(gpu, image, targets_->get(resultTarget(name_)), "transmission");
    }

private:
    const FrameTargets* targets_;
    std::string name_;
    glm::uvec4 tracing_;
    bool present_;         // the scene has materials of this pass
    bool cleared_ = false; // the raw signal and the result have been written once
    PixelList pixels_;     // those of the pass's materials
    ComputeStage select_;
    ComputeStage trace_;
    SignalDenoiser denoiser_;
    ComputeStage composite_;
};

PassRegistration transmissionRegistration(
    const std::string& name, std::string description, Transmitter transmitter,
    std::unique_ptr<Pass> (*create)(gpu::Context&, const FrameResources&, const Settings&)) {
    PassRegistration registration{
        name,
        std::move(description),
        frames::kHybrid,
        true,
        {.creates = {{rawTarget(name), kFormat, TargetScale::Full, false,
                      vk::ImageUsageFlagBits::eStorage,
                      "one path per pixel through the transmission lobe, 1 (.w)"},
                     {resultTarget(name), kFormat, TargetScale::Full, false,
                      vk::ImageUsageFlagBits::eStorage,
                      "the denoised transmitted light added to the colour"}},
         .reads = {required("gbuffer.visibility"), required(kColorTarget)},
         .modifies = {kColorTarget}},
        create,
        {{name + ".depth", SettingType::Int, 12.0, 1.0, 32.0,
          transmitter == Transmitter::Glass
              ? "path vertices followed from the glass (each interface is one)"
              : "path vertices followed from the translucent surface"}}};
    // Temporal only by default: a spatial filter would blur what is seen through the glass.
    return SignalDenoiser::addTo(std::move(registration), 0);
}

template <Transmitter kind>
std::unique_ptr<Pass> createTransmission(gpu::Context& gpu, const FrameResources& resources,
                                         const Settings& settings) {
    const bool glass = kind == Transmitter::Glass;
    // Each pass draws its own random numbers.
    return std::make_unique<TransmissionPass>(gpu, resources, settings,
                                              glass ? "transparency" : "translucency", kind,
                                              glass ? 0x3d5f1e27u : 0x7a4c90b3u);
}

} // namespace

PassRegistration transparency::registration() {
    return transmissionRegistration(
        "transparency",
        "ray-traced glass: refraction, Fresnel, absorption through every interface, denoised",
        Transmitter::Glass, &createTransmission<Transmitter::Glass>);
}

PassRegistration translucency::registration() {
    return transmissionRegistration(
        "translucency",
        "ray-traced translucency: light through thin sheets and thick translucent objects, "
        "denoised",
        Transmitter::Translucent, &createTransmission<Transmitter::Translucent>);
}

} // namespace glint
