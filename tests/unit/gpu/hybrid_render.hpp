#pragma once
// Renders a scene for a GPU test: with the hybrid frame, the final HDR image (R, G, B and any
// component channels the passes add) and, by name, any targets asked for; with the Embree
// reference, its image with sample statistics and path components.

#include "gpu/context.hpp"
#include "image/image.hpp"
#include "pipeline/pass_counters.hpp"
#include "scene/scene.hpp"

#include <map>
#include <string>
#include <vector>

struct HybridRender {
    glint::image::Image hdr;
    std::map<std::string, glint::image::Image> targets;
    glint::FrameCounts counts; // the last frame's, pass by pass
};

HybridRender renderHybrid(glint::gpu::Context& gpu, const glint::scene::Scene& scene,
                          vk::Extent2D extent, const std::vector<std::string>& assignments,
                          std::uint32_t frames, const std::vector<std::string>& targets = {});

glint::image::Image referenceRender(const glint::scene::Scene& scene, vk::Extent2D extent,
                                    std::uint32_t spp);

// The mean of channel `channel` of an R, G, B image.
double channelMean(const glint::image::Image& rgb, int channel);

// A setting assignment as a test name: every character that is not a letter or digit becomes _.
std::string testNameOf(std::string assignment);
