#pragma once
// The host CPU as a device: on a CPU Vulkan device (lavapipe) the CPU model and the number of
// threads that render are what its timings depend on, so they name its device class.

#include <string>

namespace glint {

// The "model name" of /proc/cpuinfo with its family and model numbers ("AMD EPYC (family 26,
// model 2)"); "unknown" where it has no model name.
std::string cpuModel();

// The threads a CPU device renders with: LP_NUM_THREADS when it is set to a number (lavapipe's
// own override; 0 renders on the calling thread alone, which is one thread), else the logical
// cores this process may run on.
int cpuDeviceThreads();

} // namespace glint
