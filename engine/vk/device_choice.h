// Which Vulkan device a `--device` choice names. Pure (names in, an index or an error out), so it is
// tested without a device; createDevice (device.h) calls it with what the instance enumerates.
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace engine {

// A choice that names no device: bad input from the user, not a Vulkan failure (so it does not derive
// from VulkanError). The message names the choice and lists the devices with their indices.
class DeviceChoiceError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// One physical device as the choice sees it, in enumeration order.
struct DeviceCandidate {
    std::string name; // VkPhysicalDeviceProperties::deviceName, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    bool cpu = false; // Mesa's llvmpipe driver or any CPU device: what "lavapipe" names
};

// The index into `devices` that `choice` names:
// - all digits: that 0-based index into the enumeration order, and nothing else (so "1" never
//   matches a name containing a 1);
// - "lavapipe" (any case): the first CPU device, or the first whose name contains "lavapipe";
// - otherwise the first device whose name contains `choice`, ignoring ASCII case.
// Throws DeviceChoiceError when nothing matches (an empty choice included: "" means "the best
// device" to createDevice, which does not ask this function).
size_t chooseDevice(std::string_view choice, std::span<const DeviceCandidate> devices);

} // namespace engine
