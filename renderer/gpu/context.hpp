#pragma once
// Headless Vulkan 1.3 context: instance (validation layers switchable), one physical device
// chosen by type preference, one queue with graphics + compute + timestamps, and the memory
// allocator. No surface, no swapchain: glint renders offscreen and reads images back.

#include "gpu/memory.hpp"
#include "gpu/vulkan.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint::gpu {

struct ContextOptions {
    // nullopt: GLINT_VALIDATION=0/1 from the environment, else on in debug builds only.
    std::optional<bool> validation;
    // nullopt: GLINT_DEVICE=N from the environment, else the preferred device.
    std::optional<int> deviceIndex;
};

struct DeviceInfo {
    int index = 0;
    std::string name;
    std::string type; // "discrete", "integrated", "virtual", "cpu", "other"
    std::string driverName;
    std::string driverInfo;
    std::string apiVersion;
    std::uint32_t vendorId = 0;
    std::uint32_t deviceId = 0;
    bool usable = false; // Vulkan 1.3 with a graphics+compute queue that has timestamps
    bool chosen = false;
};

struct ValidationCounts {
    std::uint32_t errors = 0;
    std::uint32_t warnings = 0;
};

// Lists the devices the loader reports and marks the one a Context with `options` would pick.
// Throws InputError when there is no usable device or the requested index is out of range.
std::vector<DeviceInfo> listDevices(const ContextOptions& options = {});

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    const vk::raii::Device& device() const { return device_; }
    const vk::raii::PhysicalDevice& physicalDevice() const { return physical_; }
    vk::Queue queue() const { return *queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    const vk::raii::CommandPool& commandPool() const { return commandPool_; }
    MemoryAllocator& memory() { return *memory_; }

    const DeviceInfo& info() const { return info_; }
    const vk::PhysicalDeviceLimits& limits() const { return limits_; }
    std::uint32_t timestampValidBits() const { return timestampValidBits_; }
    // Pipeline statistics queries (a core feature, enabled when the device has it).
    bool pipelineStatistics() const { return pipelineStatistics_; }

    bool validationEnabled() const { return validation_; }
    ValidationCounts validationCounts() const;

    // A VK_EXT_debug_utils label around the commands between the two (a pass's name in a
    // capture tool); nothing where the instance lacks the extension.
    bool debugLabels() const { return debugLabels_; }
    void beginLabel(vk::CommandBuffer cmd, const std::string& name) const;
    void endLabel(vk::CommandBuffer cmd) const;

    // Records one-shot commands, submits them and waits for completion.
    void submitAndWait(const std::function<void(vk::CommandBuffer)>& record);

    struct MessageCounters {
        std::atomic<std::uint32_t> errors{0};
        std::atomic<std::uint32_t> warnings{0};
    };

private:
    bool validation_;
    bool debugLabels_ = false;
    std::unique_ptr<MessageCounters> counters_;
    vk::raii::Context loader_;
    vk::raii::Instance instance_{nullptr};
    vk::raii::DebugUtilsMessengerEXT messenger_{nullptr};
    vk::raii::PhysicalDevice physical_{nullptr};
    DeviceInfo info_;
    vk::PhysicalDeviceLimits limits_;
    std::uint32_t queueFamily_ = 0;
    std::uint32_t timestampValidBits_ = 0;
    bool pipelineStatistics_ = false;
    vk::raii::Device device_{nullptr};
    vk::raii::Queue queue_{nullptr};
    vk::raii::CommandPool commandPool_{nullptr};
    std::unique_ptr<MemoryAllocator> memory_;
};

} // namespace glint::gpu
