#include "pipeline/injection.hpp"

#include "core/error.hpp"
#include "pipeline/injection_spin.comp.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace glint {

namespace {

double parseNumber(const std::string& text, const char* variable) {
    try {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size() && value > 0.0)
            return value;
    } catch (const std::exception&) {
    }
    throw InputError(std::string(variable) + ": \"" + text + "\" is not a positive number");
}

} // namespace

struct WorkInjection::Gpu {
    gpu::ComputePipeline pipeline;
    gpu::Buffer sink;

    explicit Gpu(gpu::Context& context)
        : pipeline(context, pipeline_injection_spin_comp,
                   {.bindings = {vk::DescriptorType::eStorageBuffer}})
        , sink(context, 8 * sizeof(float), vk::BufferUsageFlagBits::eStorageBuffer,
               gpu::MemoryUse::DeviceLocal) {}

    // `groups` workgroups of fixed work each: the amount of work scales with `groups`.
    void dispatch(vk::CommandBuffer cmd, std::uint32_t groups) const {
        // The previous spin's write to the sink must land before this one writes it again.
        const vk::MemoryBarrier2 barrier(
            vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite,
            vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite);
        cmd.pipelineBarrier2(vk::DependencyInfo({}, barrier));
        pipeline.bind(cmd);
        pipeline.pushDescriptors(cmd, gpu::DescriptorWrites().storageBuffer(0, sink.handle()));
        cmd.dispatch(groups, 1, 1);
    }
};

WorkInjection::WorkInjection(gpu::Context& context) {
    const char* value = std::getenv("GLINT_INJECT_WORK");
    if (!value || !*value)
        return;
    const std::string text = value;
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0)
        throw InputError("GLINT_INJECT_WORK: expected <pass>:<microseconds>, got \"" + text + "\"");
    pass_ = text.substr(0, colon);
    std::string amount = text.substr(colon + 1);
    const bool fixed = amount.size() > 2 && amount.ends_with("wg");
    if (fixed)
        amount.resize(amount.size() - 2);
    const double quantity = parseNumber(amount, "GLINT_INJECT_WORK");
    gpu_ = std::make_unique<Gpu>(context);
    if (fixed) {
        iterations_ = static_cast<std::uint32_t>(std::clamp(quantity, 1.0, 1.0e7));
        std::fprintf(stderr, "GLINT_INJECT_WORK: %u workgroups in pass %s\n", iterations_,
                     pass_.c_str());
        return;
    }

    // Seconds for `groups`, the best of five (the least disturbed by other load).
    const auto timed = [&](std::uint32_t iterations) {
        double best = 1e30;
        for (int i = 0; i < 5; ++i) {
            const auto start = std::chrono::steady_clock::now();
            context.submitAndWait([&](vk::CommandBuffer cmd) { gpu_->dispatch(cmd, iterations); });
            best = std::min(
                best,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        return best;
    };
    constexpr std::uint32_t kShort = 16, kLong = 256; // workgroups
    timed(kShort);                                    // the first dispatch compiles the shader
    const double longSeconds = timed(kLong), shortSeconds = timed(kShort);
    const double perIteration =
        std::max((longSeconds - shortSeconds) / double(kLong - kShort), 1e-12);
    iterations_ =
        static_cast<std::uint32_t>(std::clamp(quantity * 1e-6 / perIteration, 1.0, 1.0e7));
    std::fprintf(stderr, "GLINT_INJECT_WORK: %u workgroups of %.1f us in pass %s\n", iterations_,
                 perIteration * 1e6, pass_.c_str());
}

WorkInjection::~WorkInjection() = default;

void WorkInjection::record(vk::CommandBuffer cmd, const std::string& pass) const {
    if (iterations_ > 0 && pass == pass_)
        gpu_->dispatch(cmd, iterations_);
}

void applyInjectedBias(image::Image& image) {
    const char* value = std::getenv("GLINT_INJECT_BIAS");
    if (!value || !*value)
        return;
    const float factor = static_cast<float>(parseNumber(value, "GLINT_INJECT_BIAS"));
    const int channels = image.channelCount();
    for (int c = 0; c < channels; ++c) {
        const std::string& name = image.channels[static_cast<std::size_t>(c)];
        if (name != "R" && name != "G" && name != "B")
            continue;
        for (std::size_t p = 0; p < image.pixelCount(); ++p)
            image.pixels[p * channels + c] *= factor;
    }
}

void applyInjectedDefaults(Settings& settings) {
    const char* value = std::getenv("GLINT_INJECT_DEFAULTS");
    if (!value || !*value)
        return;
    std::string list = value;
    for (std::size_t start = 0; start <= list.size();) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        try {
            settings.assign(list.substr(start, comma - start));
        } catch (const InputError& e) {
            throw InputError(std::string("GLINT_INJECT_DEFAULTS: ") + e.what());
        }
        start = comma + 1;
    }
}

} // namespace glint
