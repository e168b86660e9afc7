#pragma once
// The frame's render targets, created from the enabled passes' declared I/O (pipeline/pass_io.hpp):
// checked in frame order, looked up by name, history swapped and invalidated by the frame, and a
// 1x1 fallback for each optional read whose writer is off.

#include "gpu/resources.hpp"
#include "pipeline/pass_io.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace glint {

// An enabled pass's name and its declared I/O, in frame order.
struct PassDeclaration {
    std::string pass;
    const PassIo* io;
};

// One target of the frame, as `glint render --list-targets` prints it.
struct TargetInfo {
    std::string name;
    vk::Format format;
    TargetScale scale;
    bool history;
    std::string writer; // the pass that creates it ("frame" for color)
    std::string description;
};

class FrameTargets {
public:
    // Throws InputError naming the pass and the target when a required read has no earlier
    // writer, a `.previous` read names no history target, or two passes create one name.
    FrameTargets(gpu::Context& gpu, vk::Extent2D extent,
                 const std::vector<PassDeclaration>& passes);
    ~FrameTargets();

    // A target by name, `<name>.previous` of a history target, or an optional read's fallback;
    // a name nothing declared is a logic_error (a pass reading what it did not declare).
    gpu::Texture& get(const std::string& name) const;
    // Whether a pass of this frame writes `name` (false where a fallback stands in).
    bool written(const std::string& name) const;
    vk::Extent2D extent(const std::string& name) const { return get(name).extent(); }

    // Whether `<name>.previous` holds the frame before this one. Cleared by invalidateHistory
    // (first frame, resize, camera cut, scene change); set once a frame has written the target.
    bool historyValid(const std::string& name) const;
    // Frames recorded since the history was last invalidated (0 in a frame that starts afresh):
    // for state a pass keeps outside targets, such as the path tracer's accumulation.
    std::uint64_t framesSinceReset() const { return framesSinceReset_; }
    void invalidateHistory();
    // Before recording a frame: every history target's contents become its `.previous`.
    void beginFrame();
    // After recording a frame: the history targets hold a frame their next frame can use.
    void endFrame();
    // Recreates every target at `extent`; history becomes invalid.
    void resize(gpu::Context& gpu, vk::Extent2D extent);

    const std::vector<TargetInfo>& targets() const { return infos_; }

private:
    struct Slot {
        std::unique_ptr<gpu::Texture> current, previous;
        bool previousValid = false;
    };
    void create(gpu::Context& gpu, vk::Extent2D extent);

    std::vector<TargetInfo> infos_;
    std::vector<vk::ImageUsageFlags> usages_; // per infos_ entry
    std::map<std::string, Slot> slots_;
    std::map<std::string, std::unique_ptr<gpu::Texture>> fallbacks_;
    std::uint64_t framesSinceReset_ = 0;
};

// The frame's target with no writer declaration: linear HDR colour (kColorTarget).
TargetDeclaration colorTargetDeclaration();

vk::Extent2D scaledExtent(vk::Extent2D extent, TargetScale scale);

} // namespace glint
