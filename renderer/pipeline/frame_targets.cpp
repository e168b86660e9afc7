#include "pipeline/frame_targets.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <stdexcept>

namespace glint {

namespace {

bool isPrevious(const std::string& name) {
    const std::string suffix = kPreviousSuffix;
    return name.size() > suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string withoutPrevious(const std::string& name) {
    return name.substr(0, name.size() - std::string(kPreviousSuffix).size());
}

std::unique_ptr<gpu::Texture> clearedImage(gpu::Context& gpu, vk::Format format, Fallback value) {
    using U = vk::ImageUsageFlagBits;
    auto image = std::make_unique<gpu::Texture>(gpu, vk::Extent2D(1, 1), format,
                                                U::eStorage | U::eTransferDst | U::eTransferSrc);
    const float level = value == Fallback::White ? 1.0f : 0.0f;
    gpu.submitAndWait([&](vk::CommandBuffer cmd) {
        image->transition(cmd, gpu::states::transferDestination());
        cmd.clearColorImage(image->image(), vk::ImageLayout::eTransferDstOptimal,
                            vk::ClearColorValue(std::array<float, 4>{level, level, level, level}),
                            vk::ImageSubresourceRange(vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1));
    });
    return image;
}

} // namespace

vk::Extent2D scaledExtent(vk::Extent2D extent, TargetScale scale) {
    const auto divisor = static_cast<std::uint32_t>(scale);
    return {(extent.width + divisor - 1) / divisor, (extent.height + divisor - 1) / divisor};
}

TargetDeclaration colorTargetDeclaration() {
    using U = vk::ImageUsageFlagBits;
    return {kColorTarget,
            vk::Format::eR32G32B32A32Sfloat,
            TargetScale::Full,
            false,
            U::eStorage | U::eColorAttachment | U::eTransferSrc | U::eTransferDst | U::eSampled,
            "linear HDR radiance: what --out writes"};
}

FrameTargets::FrameTargets(gpu::Context& gpu, vk::Extent2D extent,
                           const std::vector<PassDeclaration>& passes) {
    const auto declare = [&](const TargetDeclaration& target, const std::string& writer) {
        const auto same = [&](const TargetInfo& info) { return info.name == target.name; };
        if (const auto found = std::find_if(infos_.begin(), infos_.end(), same);
            found != infos_.end())
            throw InputError("pass '" + writer + "' creates target '" + target.name +
                             "', which pass '" + found->writer + "' already creates");
        infos_.push_back(
            {target.name, target.format, target.scale, target.history, writer, target.description});
        usages_.push_back(target.usage);
    };
    declare(colorTargetDeclaration(), "frame");
    for (const PassDeclaration& pass : passes)
        for (const TargetDeclaration& target : pass.io->creates)
            declare(target, pass.pass);

    const auto find = [&](const std::string& name) {
        return std::find_if(infos_.begin(), infos_.end(),
                            [&](const TargetInfo& info) { return info.name == name; });
    };
    // Which targets exist before each pass: the frame's colour, then each pass's creations.
    std::vector<std::string> written = {kColorTarget};
    const auto writtenBefore = [&](const std::string& name) {
        return std::find(written.begin(), written.end(), name) != written.end();
    };
    for (const PassDeclaration& pass : passes) {
        for (const TargetRead& read : pass.io->reads) {
            if (isPrevious(read.name)) {
                const auto target = find(withoutPrevious(read.name));
                if (target != infos_.end() && target->history)
                    continue;
                if (target == infos_.end() && read.optional) {
                    fallbacks_.emplace(read.name, clearedImage(gpu, read.format, read.fallback));
                    continue;
                }
                throw InputError(
                    "pass '" + pass.pass + "' reads '" + read.name + "', but " +
                    (target == infos_.end()
                         ? "no pass of this frame creates '" + withoutPrevious(read.name) + "'"
                         : "'" + target->name + "' keeps no history"));
            }
            if (writtenBefore(read.name))
                continue;
            if (read.optional && find(read.name) == infos_.end()) {
                fallbacks_.emplace(read.name, clearedImage(gpu, read.format, read.fallback));
                continue;
            }
            throw InputError("pass '" + pass.pass + "' reads target '" + read.name + "', which " +
                             (find(read.name) == infos_.end()
                                  ? std::string("no pass of this frame writes (is its pass off?)")
                                  : "pass '" + find(read.name)->writer + "' writes only later"));
        }
        for (const std::string& name : pass.io->modifies)
            if (!writtenBefore(name))
                throw InputError("pass '" + pass.pass + "' writes target '" + name +
                                 "', which no earlier pass creates");
        for (const TargetDeclaration& target : pass.io->creates)
            written.push_back(target.name);
    }
    create(gpu, extent);
}

FrameTargets::~FrameTargets() = default;

void FrameTargets::create(gpu::Context& gpu, vk::Extent2D extent) {
    slots_.clear();
    for (std::size_t i = 0; i < infos_.size(); ++i) {
        const TargetInfo& info = infos_[i];
        // Every target can be read back (tests, debug views).
        const vk::ImageUsageFlags usage = usages_[i] | vk::ImageUsageFlagBits::eTransferSrc;
        const vk::Extent2D size = scaledExtent(extent, info.scale);
        Slot& slot = slots_[info.name];
        slot.current = std::make_unique<gpu::Texture>(gpu, size, info.format, usage);
        if (info.history)
            slot.previous = std::make_unique<gpu::Texture>(gpu, size, info.format, usage);
    }
}

gpu::Texture& FrameTargets::get(const std::string& name) const {
    if (const auto found = slots_.find(name); found != slots_.end())
        return *found->second.current;
    if (const auto fallback = fallbacks_.find(name); fallback != fallbacks_.end())
        return *fallback->second;
    if (isPrevious(name))
        if (const auto found = slots_.find(withoutPrevious(name));
            found != slots_.end() && found->second.previous)
            return *found->second.previous;
    throw std::logic_error("render target '" + name + "' is not declared by any pass");
}

bool FrameTargets::written(const std::string& name) const {
    return slots_.contains(isPrevious(name) ? withoutPrevious(name) : name);
}

bool FrameTargets::historyValid(const std::string& name) const {
    const auto found = slots_.find(name);
    if (found == slots_.end() || !found->second.previous)
        throw std::logic_error("render target '" + name + "' keeps no history");
    return found->second.previousValid;
}

void FrameTargets::invalidateHistory() {
    for (auto& [name, slot] : slots_)
        slot.previousValid = false;
    framesSinceReset_ = 0;
}

void FrameTargets::beginFrame() {
    for (auto& [name, slot] : slots_)
        if (slot.previous)
            std::swap(slot.current, slot.previous);
}

void FrameTargets::endFrame() {
    for (auto& [name, slot] : slots_)
        slot.previousValid = slot.previous != nullptr;
    ++framesSinceReset_;
}

void FrameTargets::resize(gpu::Context& gpu, vk::Extent2D extent) {
    create(gpu, extent);
    framesSinceReset_ = 0;
}

} // namespace glint
