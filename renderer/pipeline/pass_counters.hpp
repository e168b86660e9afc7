#pragma once
// Low-noise counts per pass, beside the timestamps: they do not move with the machine's load, so
// the regression gate can tell a change in the work done from noise in its duration.
//   rays, bvh_nodes       rays traced and BVH inner nodes visited by the pass's shaders: the
//                         scene's ray counters (pipeline/gpu_scene_bindings.glsl), copied out
//                         and cleared after every pass, so new passes are counted unchanged;
//   vertex_invocations, clipping_primitives, fragment_invocations, compute_invocations
//                         a pipeline statistics query around the pass (when the device has
//                         pipelineStatisticsQuery).
// One readback region and one query range per frame in flight, read when the frame's fence has
// signalled, like the timestamps.

#include "gpu/context.hpp"
#include "gpu/resources.hpp"
#include "pipeline/gpu_scene.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace glint {

using PassCounts = std::map<std::string, std::uint64_t>; // counter -> value
using FrameCounts = std::map<std::string, PassCounts>;   // pass -> its counts

class PassCounters {
public:
    // `scene` may be null (frames without a scene trace no rays; only statistics are counted).
    PassCounters(gpu::Context& gpu, std::uint32_t framesInFlight,
                 std::vector<std::string> passNames, const GpuScene* scene);

    void beginFrame(vk::CommandBuffer cmd, std::uint32_t slot);
    // Around pass `pass` (an index into the names) of the frame, outside its timing scope so copies
    // are not timed.
    void beginPass(vk::CommandBuffer cmd, std::uint32_t slot, std::uint32_t pass);
    void endPass(vk::CommandBuffer cmd, std::uint32_t slot, std::uint32_t pass);
    void endFrame(vk::CommandBuffer cmd);

    // The counts of the frame last recorded in `slot`; call after its fence signalled.
    FrameCounts collect(std::uint32_t slot) const;

private:
    std::vector<std::string> passNames_;
    std::uint32_t passCount_;
    const GpuScene* scene_;
    gpu::Context& gpu_;
    bool statistics_;
    std::optional<vk::raii::QueryPool> queries_; // framesInFlight x passCount
    gpu::Buffer readback_; // framesInFlight x passCount x the ray counters' 4 words
};

} // namespace glint
