#include "gpu/context.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>

namespace glint::gpu {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool validationWanted(const ContextOptions& options) {
    if (options.validation)
        return *options.validation;
    if (const char* env = std::getenv("GLINT_VALIDATION"))
        return std::string(env) != "0";
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}

std::optional<int> requestedDevice(const ContextOptions& options) {
    if (options.deviceIndex)
        return options.deviceIndex;
    if (const char* env = std::getenv("GLINT_DEVICE")) {
        char* end = nullptr;
        const long index = std::strtol(env, &end, 10);
        if (end == env || *end != '\0' || index < 0)
            throw InputError("GLINT_DEVICE='" + std::string(env) +
                             "': expected a device index (see `glint devices`)");
        return static_cast<int>(index);
    }
    return std::nullopt;
}

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
    auto* counters = static_cast<Context::MessageCounters*>(user);
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        ++counters->errors;
        std::cerr << "vulkan validation error: " << data->pMessage << "\n";
    } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        ++counters->warnings;
        std::cerr << "vulkan validation warning: " << data->pMessage << "\n";
    }
    return VK_FALSE;
}

std::string typeName(vk::PhysicalDeviceType type) {
    switch (type) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
        return "discrete";
    case vk::PhysicalDeviceType::eIntegratedGpu:
        return "integrated";
    case vk::PhysicalDeviceType::eVirtualGpu:
        return "virtual";
    case vk::PhysicalDeviceType::eCpu:
        return "cpu";
    default:
        return "other";
    }
}

// Discrete GPUs first, then integrated, virtual, and software rasterisers such as lavapipe last.
int typePreference(vk::PhysicalDeviceType type) {
    switch (type) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
        return 4;
    case vk::PhysicalDeviceType::eIntegratedGpu:
        return 3;
    case vk::PhysicalDeviceType::eVirtualGpu:
        return 2;
    case vk::PhysicalDeviceType::eCpu:
        return 1;
    default:
        return 0;
    }
}

std::optional<std::uint32_t> findQueueFamily(const vk::raii::PhysicalDevice& physical) {
    const auto families = physical.getQueueFamilyProperties();
    const auto wanted = vk::QueueFlagBits::eGraphics | vk::QueueFlagBits::eCompute;
    for (std::uint32_t i = 0; i < families.size(); ++i)
        if ((families[i].queueFlags & wanted) == wanted && families[i].timestampValidBits > 0)
            return i;
    return std::nullopt;
}

DeviceInfo describe(const vk::raii::PhysicalDevice& physical, int index) {
    const auto chain =
        physical
            .getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties>();
    const auto& properties = chain.get<vk::PhysicalDeviceProperties2>().properties;
    const auto& driver = chain.get<vk::PhysicalDeviceDriverProperties>();
    DeviceInfo info;
    info.index = index;
    info.name = properties.deviceName.data();
    info.type = typeName(properties.deviceType);
    info.driverName = driver.driverName.data();
    info.driverInfo = driver.driverInfo.data();
    info.apiVersion = std::to_string(VK_API_VERSION_MAJOR(properties.apiVersion)) + "." +
                      std::to_string(VK_API_VERSION_MINOR(properties.apiVersion)) + "." +
                      std::to_string(VK_API_VERSION_PATCH(properties.apiVersion));
    info.vendorId = properties.vendorID;
    info.deviceId = properties.deviceID;
    info.usable = properties.apiVersion >= VK_API_VERSION_1_3 && findQueueFamily(physical) &&
                  properties.limits.timestampComputeAndGraphics;
    return info;
}

// `debugUtils` (when given) tells whether VK_EXT_debug_utils is on: enabled wherever the loader
// offers it, for pass labels in capture tools, and required by validation's messenger.
vk::raii::Instance createInstance(const vk::raii::Context& loader, bool validation,
                                  bool* debugUtils = nullptr) {
    const vk::ApplicationInfo app("glint", 1, "glint", 1, VK_API_VERSION_1_3);
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    const auto offered = loader.enumerateInstanceExtensionProperties();
    const bool labels = std::any_of(offered.begin(), offered.end(), [](const auto& e) {
        return std::string(e.extensionName.data()) == VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    });
    if (labels)
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils)
        *debugUtils = labels;
    if (validation) {
        const auto available = loader.enumerateInstanceLayerProperties();
        const bool present = std::any_of(available.begin(), available.end(), [](const auto& l) {
            return std::string(l.layerName.data()) == kValidationLayer;
        });
        if (!present)
            throw InputError(std::string("validation requested but ") + kValidationLayer +
                             " is not installed (apt-get install vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        if (!labels) // the layer provides it
            extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    try {
        return vk::raii::Instance(loader, vk::InstanceCreateInfo({}, &app, layers, extensions));
    } catch (const vk::SystemError& e) {
        throw InputError(std::string("cannot create a Vulkan instance (is a Vulkan driver such as "
                                     "mesa-vulkan-drivers installed?): ") +
                         e.what());
    }
}

struct Selection {
    std::vector<DeviceInfo> devices;
    int chosen;
};

Selection selectDevice(const std::vector<vk::raii::PhysicalDevice>& physicals,
                       const ContextOptions& options) {
    Selection selection{{}, -1};
    for (std::size_t i = 0; i < physicals.size(); ++i)
        selection.devices.push_back(describe(physicals[i], static_cast<int>(i)));
    if (selection.devices.empty())
        throw InputError("no Vulkan device found (install mesa-vulkan-drivers for lavapipe, or "
                         "check VK_ICD_FILENAMES)");
    if (const auto requested = requestedDevice(options)) {
        if (*requested >= static_cast<int>(selection.devices.size()))
            throw InputError("device " + std::to_string(*requested) +
                             " does not exist: " + std::to_string(selection.devices.size()) +
                             " device(s) found (see `glint devices`)");
        if (!selection.devices[*requested].usable)
            throw InputError("device " + std::to_string(*requested) + " (" +
                             selection.devices[*requested].name +
                             ") lacks Vulkan 1.3 or a timestamp-capable graphics+compute queue");
        selection.chosen = *requested;
    } else {
        int best = -1;
        for (std::size_t i = 0; i < physicals.size(); ++i) {
            if (!selection.devices[i].usable)
                continue;
            const int score = typePreference(physicals[i].getProperties().deviceType);
            if (best < 0 || score > typePreference(physicals[best].getProperties().deviceType))
                best = static_cast<int>(i);
        }
        if (best < 0)
            throw InputError("no Vulkan 1.3 device with a timestamp-capable graphics+compute "
                             "queue found (see `glint devices`)");
        selection.chosen = best;
    }
    selection.devices[selection.chosen].chosen = true;
    return selection;
}

} // namespace

std::vector<DeviceInfo> listDevices(const ContextOptions& options) {
    vk::raii::Context loader;
    vk::raii::Instance instance = createInstance(loader, false);
    return selectDevice(vk::raii::PhysicalDevices(instance), options).devices;
}

Context::Context(const ContextOptions& options)
    : validation_(validationWanted(options))
    , counters_(std::make_unique<MessageCounters>()) {
    instance_ = createInstance(loader_, validation_, &debugLabels_);
    if (validation_) {
        using Severity = vk::DebugUtilsMessageSeverityFlagBitsEXT;
        using Type = vk::DebugUtilsMessageTypeFlagBitsEXT;
        messenger_ = vk::raii::DebugUtilsMessengerEXT(
            instance_, vk::DebugUtilsMessengerCreateInfoEXT(
                           {}, Severity::eError | Severity::eWarning,
                           Type::eGeneral | Type::eValidation | Type::ePerformance,
                           &onValidationMessage, counters_.get()));
    }

    vk::raii::PhysicalDevices physicals(instance_);
    const Selection selection = selectDevice(physicals, options);
    physical_ = std::move(physicals[selection.chosen]);
    info_ = selection.devices[selection.chosen];
    limits_ = physical_.getProperties().limits;
    queueFamily_ = *findQueueFamily(physical_);
    timestampValidBits_ = physical_.getQueueFamilyProperties()[queueFamily_].timestampValidBits;

    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queueInfo({}, queueFamily_, 1, &priority);
    const std::vector<const char*> extensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    const vk::PhysicalDeviceFeatures available = physical_.getFeatures();
    pipelineStatistics_ = available.pipelineStatisticsQuery;
    // Stores in vertex and fragment stages: their shaders declare the scene's ray counters.
    vk::PhysicalDeviceFeatures core;
    core.setPipelineStatisticsQuery(available.pipelineStatisticsQuery)
        .setVertexPipelineStoresAndAtomics(available.vertexPipelineStoresAndAtomics)
        .setFragmentStoresAndAtomics(available.fragmentStoresAndAtomics);
    vk::StructureChain<vk::DeviceCreateInfo, vk::PhysicalDeviceVulkan12Features,
                       vk::PhysicalDeviceVulkan13Features>
        chain;
    chain.get<vk::DeviceCreateInfo>()
        .setQueueCreateInfos(queueInfo)
        .setPEnabledExtensionNames(extensions)
        .setPEnabledFeatures(&core);
    chain.get<vk::PhysicalDeviceVulkan12Features>().setHostQueryReset(true).setScalarBlockLayout(
        true);
    // maintenance4 is mandatory in Vulkan 1.3 and lets SPIR-V 1.6 shaders use LocalSizeId.
    chain.get<vk::PhysicalDeviceVulkan13Features>()
        .setDynamicRendering(true)
        .setSynchronization2(true)
        .setMaintenance4(true);
    device_ = vk::raii::Device(physical_, chain.get<vk::DeviceCreateInfo>());
    queue_ = vk::raii::Queue(device_, queueFamily_, 0);
    commandPool_ = vk::raii::CommandPool(
        device_, vk::CommandPoolCreateInfo(vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                                           queueFamily_));
    memory_ = std::make_unique<MemoryAllocator>(device_, physical_);
}

Context::~Context() {
    if (*device_)
        device_.waitIdle();
}

void Context::beginLabel(vk::CommandBuffer cmd, const std::string& name) const {
    if (debugLabels_)
        cmd.beginDebugUtilsLabelEXT(vk::DebugUtilsLabelEXT(name.c_str()), *device_.getDispatcher());
}

void Context::endLabel(vk::CommandBuffer cmd) const {
    if (debugLabels_)
        cmd.endDebugUtilsLabelEXT(*device_.getDispatcher());
}

ValidationCounts Context::validationCounts() const {
    return {counters_->errors.load(), counters_->warnings.load()};
}

void Context::submitAndWait(const std::function<void(vk::CommandBuffer)>& record) {
    vk::raii::CommandBuffers buffers(
        device_, vk::CommandBufferAllocateInfo(*commandPool_, vk::CommandBufferLevel::ePrimary, 1));
    vk::CommandBuffer cmd = *buffers[0];
    cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
    record(cmd);
    cmd.end();
    vk::raii::Fence fence(device_, vk::FenceCreateInfo());
    queue_.submit(vk::SubmitInfo({}, {}, cmd), *fence);
    if (device_.waitForFences(*fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
        throw std::runtime_error("waiting for a one-shot submission failed");
}

} // namespace glint::gpu
