#include "copy_pass.hpp"

#include "pipeline/compute_stage.hpp"
#include "unit/gpu/test_pass/copy_target.comp.h"

#include <algorithm>

namespace glint::test_passes {

namespace {

constexpr auto kFormat = vk::Format::eR32G32B32A32Sfloat;

// Copies each (source, destination) pair with the shared copy stage.
class CopyPass : public Pass {
public:
    CopyPass(gpu::Context& gpu, std::vector<std::pair<std::string, std::string>> copies) {
        for (const auto& [source, destination] : copies)
            stages_.emplace_back(destination, ComputeStage(gpu, unit_gpu_test_pass_copy_target_comp,
                                                           {source, destination}));
    }

    void record(PassContext& context) override {
        for (const auto& [destination, stage] : stages_)
            stage.dispatch(context, context.target(destination).extent());
    }

private:
    std::vector<std::pair<std::string, ComputeStage>> stages_;
};

std::unique_ptr<Pass> createNormalCopy(gpu::Context& gpu, const FrameResources&, const Settings&) {
    return std::make_unique<CopyPass>(gpu, std::vector<std::pair<std::string, std::string>>{
                                               {"gbuffer.normal_depth", "normal_copy.full"},
                                               {"gbuffer.normal_depth", "normal_copy.half"}});
}

std::unique_ptr<Pass> createFallbackCopy(gpu::Context& gpu, const FrameResources&,
                                         const Settings&) {
    return std::make_unique<CopyPass>(
        gpu, std::vector<std::pair<std::string, std::string>>{
                 {"absent.white", "fallback_copy.white"}, {"absent.black", "fallback_copy.black"}});
}

std::unique_ptr<Pass> createOrphanReader(gpu::Context& gpu, const FrameResources&,
                                         const Settings&) {
    return std::make_unique<CopyPass>(gpu, std::vector<std::pair<std::string, std::string>>{});
}

TargetDeclaration target(std::string name, TargetScale scale = TargetScale::Full,
                         bool history = false) {
    return {std::move(name), kFormat, scale, history};
}

} // namespace

PassRegistration normalCopyPass() {
    return {"normal_copy",
            "test: copies the G-buffer's normals",
            frames::kHybrid,
            true,
            {.creates = {target("normal_copy.full", TargetScale::Full, true),
                         target("normal_copy.half", TargetScale::Half)},
             .reads = {required("gbuffer.normal_depth")}},
            &createNormalCopy};
}

PassRegistration fallbackCopyPass() {
    return {"fallback_copy",
            "test: copies two absent optional targets",
            frames::kHybrid,
            true,
            {.creates = {target("fallback_copy.white"), target("fallback_copy.black")},
             .reads = {optional("absent.white", Fallback::White),
                       optional("absent.black", Fallback::Black)}},
            &createFallbackCopy};
}

PassRegistration orphanReaderPass() {
    return {"orphan_reader",
            "test: reads what no pass writes",
            frames::kHybrid,
            true,
            {.creates = {}, .reads = {required("nobody.writes")}},
            &createOrphanReader};
}

std::vector<PassRegistration> withPass(const std::vector<PassRegistration>& registry,
                                       PassRegistration pass, const std::string& after) {
    std::vector<PassRegistration> result = registry;
    const auto position = std::find_if(result.begin(), result.end(),
                                       [&](const PassRegistration& p) { return p.name == after; });
    result.insert(position == result.end() ? position : position + 1, std::move(pass));
    return result;
}

} // namespace glint::test_passes
