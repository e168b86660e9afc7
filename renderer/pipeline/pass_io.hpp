#pragma once
// What a pass reads and writes, declared with its registration. The frame creates every target
// from these tables, binds them by name, owns history and checks before the first frame that
// every required read has an earlier writer.

#include "gpu/context.hpp"

#include <string>
#include <vector>

namespace glint {

// The frame's own colour target: linear HDR radiance, RGBA32F, what --out writes. It exists in
// every frame; passes write it (sky, lighting, TAA, path tracer) and read it (TAA, tonemap).
inline constexpr const char* kColorTarget = "color";
// Suffix of the previous frame's contents of a history target ("gbuffer.normal_depth.previous").
inline constexpr const char* kPreviousSuffix = ".previous";

// A target's extent is the frame's divided by its scale, rounded up.
enum class TargetScale : std::uint32_t { Full = 1, Half = 2, Quarter = 4 };

// A target a pass creates. Other passes read it by name; a history target also keeps its previous
// frame's contents as `<name>.previous`, swapped by the frame before each frame.
struct TargetDeclaration {
    std::string name;
    vk::Format format;
    TargetScale scale = TargetScale::Full;
    bool history = false;
    vk::ImageUsageFlags usage = vk::ImageUsageFlagBits::eStorage;
    std::string description{};
};

// What an optional read binds when no pass of the frame writes its target: a 1x1 image.
enum class Fallback { Black, White };

// A target a pass reads that an earlier pass (or the frame, for `color`) writes. An optional
// read whose writer is off binds `fallback`, a frame-owned 1x1 image of `format`, so the reader
// does not change when the writer is added or removed; shaders read optional targets with
// clamped coordinates (GLINT_LOAD_CLAMPED in pipeline/frame_bindings.glsl).
struct TargetRead {
    std::string name;
    bool optional = false;
    Fallback fallback = Fallback::White;
    vk::Format format = vk::Format::eR32G32B32A32Sfloat; // of the fallback
};

struct PassIo {
    std::vector<TargetDeclaration> creates; // targets this pass writes first
    std::vector<TargetRead> reads;          // targets of earlier passes, or `.previous` of history
    std::vector<std::string> modifies{};    // existing targets it writes again (`color`)
};

// Shorthands for declarations.
TargetRead required(std::string name);
TargetRead optional(std::string name, Fallback fallback);
// `a` and `b` together: a pass and the helpers it records (the signal denoiser).
PassIo combine(PassIo a, const PassIo& b);

} // namespace glint
