#pragma once
// The one place that includes Vulkan-Hpp (also in the shared precompiled header). Calls that fail
// throw vk::SystemError, so every Vulkan result is checked.

#include <vulkan/vulkan_raii.hpp>
