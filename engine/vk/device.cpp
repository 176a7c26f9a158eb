#include "device.h"

#include "device_choice.h"
#include "vk_check.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>

namespace engine {

namespace {

std::atomic<uint32_t> gValidationErrors{0};

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void*)
{
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        gValidationErrors.fetch_add(1);
        std::fprintf(stderr, "validation error: %s\n", data->pMessage);
    } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        std::fprintf(stderr, "validation warning: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo()
{
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onValidationMessage;
    return info;
}

bool hasLayer(const char* name)
{
    uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool isLavapipe(VkPhysicalDevice device)
{
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(device, &props);
    return driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE || props.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

int typeScore(VkPhysicalDeviceType type)
{
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
    }
}

bool supportsVulkan13(VkPhysicalDevice device)
{
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    if (props.apiVersion < VK_API_VERSION_1_3)
        return false;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    vkGetPhysicalDeviceFeatures2(device, &f);
    return f13.dynamicRendering && f13.synchronization2 && f.features.multiDrawIndirect &&
           f.features.drawIndirectFirstInstance;
}

} // namespace

uint32_t validationErrorCount() { return gValidationErrors.load(); }
void resetValidationErrorCount() { gValidationErrors.store(0); }

std::vector<std::string> listDevices(VkInstance instance)
{
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    std::vector<std::string> names;
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        names.push_back(p.deviceName);
    }
    return names;
}

namespace {

// No driver (an ICD) behind the Vulkan loader: say so and what to do, rather than name a failed call.
std::string noDriverMessage(const std::string& reason)
{
    return "no Vulkan driver found (" + reason +
           "): install one (Mesa's lavapipe runs anywhere: Debian mesa-vulkan-drivers), or check "
           "VK_ICD_FILENAMES / VK_DRIVER_FILES";
}

void createInstance(const DeviceOptions& options, Device& dev)
{
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "sylva";
    app.pEngineName = "sylva";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> extensions = options.instanceExtensions;
    std::vector<const char*> layers;
    VkDebugUtilsMessengerCreateInfoEXT debugInfo = messengerInfo();
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    if (options.validation) {
        if (!hasLayer("VK_LAYER_KHRONOS_validation"))
            throw VulkanError("validation requested but VK_LAYER_KHRONOS_validation is not installed "
                              "(Debian: vulkan-validationlayers)");
        layers.push_back("VK_LAYER_KHRONOS_validation");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        // Chained into instance creation so vkCreateInstance and vkDestroyInstance are covered too.
        features.pNext = &debugInfo;
        info.pNext = &features;
    }
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    const VkResult created = vkCreateInstance(&info, nullptr, &dev.instance);
    if (created == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw VulkanError(noDriverMessage("vkCreateInstance returned VK_ERROR_INCOMPATIBLE_DRIVER"));
    VK_CHECK(created);

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(dev.instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!create)
            throw VulkanError("vkCreateDebugUtilsMessengerEXT is missing although " VK_EXT_DEBUG_UTILS_EXTENSION_NAME
                              " is enabled");
        VK_CHECK(create(dev.instance, &debugInfo, nullptr, &dev.messenger));
    }
}

// The explicit choice (chooseDevice: an index, "lavapipe" or a name), or else the best type with
// Vulkan 1.3 (never simply devices[0]).
VkPhysicalDevice pickPhysicalDevice(VkInstance instance, const std::string& choice)
{
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    // No device at all is a missing driver, whatever --device asked for (not a choice naming nothing).
    if (devices.empty())
        throw VulkanError(noDriverMessage("the Vulkan loader lists no devices"));

    const char* missing = "dynamic rendering, synchronization2 and multi-draw indirect";
    if (!choice.empty()) {
        std::vector<DeviceCandidate> candidates;
        for (VkPhysicalDevice d : devices) {
            VkPhysicalDeviceProperties p;
            vkGetPhysicalDeviceProperties(d, &p);
            candidates.push_back({p.deviceName, isLavapipe(d)});
        }
        const size_t chosen = chooseDevice(choice, candidates);
        if (!supportsVulkan13(devices[chosen]))
            throw VulkanError("Vulkan device " + std::to_string(chosen) + " (" + candidates[chosen].name +
                              ") lacks Vulkan 1.3 with " + missing);
        return devices[chosen];
    }
    VkPhysicalDevice best = VK_NULL_HANDLE;
    int bestScore = -1;
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (supportsVulkan13(d) && typeScore(p.deviceType) > bestScore) {
            bestScore = typeScore(p.deviceType);
            best = d;
        }
    }
    if (!best)
        throw VulkanError(std::string("no Vulkan 1.3 device with ") + missing +
                          " (install Mesa's lavapipe: Debian mesa-vulkan-drivers)");
    return best;
}

void describePhysicalDevice(Device& dev)
{
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(dev.physical, &props2);
    dev.properties = props2.properties;
    dev.name = dev.properties.deviceName;
    dev.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    vkGetPhysicalDeviceMemoryProperties(dev.physical, &dev.memory);

    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(dev.physical, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(dev.physical, &familyCount, families.data());
    dev.queueFamily = UINT32_MAX;
    for (uint32_t i = 0; i < familyCount; ++i)
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
            dev.queueFamily = i;
            break;
        }
    if (dev.queueFamily == UINT32_MAX)
        throw VulkanError("the chosen Vulkan device has no graphics queue");
}

void createLogicalDevice(const DeviceOptions& options, Device& dev)
{
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = dev.queueFamily;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    features2.features.multiDrawIndirect = VK_TRUE;
    features2.features.drawIndirectFirstInstance = VK_TRUE;

    std::vector<const char*> deviceExtensions;
    if (options.swapchain)
        deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features2};
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.enabledExtensionCount = uint32_t(deviceExtensions.size());
    deviceInfo.ppEnabledExtensionNames = deviceExtensions.data();
    VK_CHECK(vkCreateDevice(dev.physical, &deviceInfo, nullptr, &dev.device));
    vkGetDeviceQueue(dev.device, dev.queueFamily, 0, &dev.queue);

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = dev.queueFamily;
    VK_CHECK(vkCreateCommandPool(dev.device, &poolInfo, nullptr, &dev.commandPool));
}

} // namespace

Device createDevice(const DeviceOptions& options)
{
    Device dev;
    dev.validation = options.validation;
    try {
        createInstance(options, dev);
        dev.physical = pickPhysicalDevice(dev.instance, options.choice);
        describePhysicalDevice(dev);
        createLogicalDevice(options, dev);
    } catch (...) {
        destroyDevice(dev); // what was created so far
        throw;
    }
    return dev;
}

void destroyDevice(Device& dev)
{
    if (dev.commandPool)
        vkDestroyCommandPool(dev.device, dev.commandPool, nullptr);
    if (dev.device)
        vkDestroyDevice(dev.device, nullptr);
    if (dev.messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(dev.instance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(dev.instance, dev.messenger, nullptr);
    }
    if (dev.instance)
        vkDestroyInstance(dev.instance, nullptr);
    dev = Device{};
}

void allocateCommandBuffers(const Device& device, uint32_t count, VkCommandBuffer* buffers)
{
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = device.commandPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = count;
    VK_CHECK(vkAllocateCommandBuffers(device.device, &alloc, buffers));
}

VkFence createFence(const Device& device, bool signaled)
{
    VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    info.flags = signaled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
    VkFence fence;
    VK_CHECK(vkCreateFence(device.device, &info, nullptr, &fence));
    return fence;
}

void beginCommands(VkCommandBuffer cmd)
{
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
}

void submitCommands(const Device& device, VkCommandBuffer cmd, VkFence fence, const SubmitSemaphores& semaphores)
{
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = semaphores.wait ? 1 : 0;
    submit.pWaitSemaphoreInfos = semaphores.wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.signalSemaphoreInfoCount = semaphores.signal ? 1 : 0;
    submit.pSignalSemaphoreInfos = semaphores.signal;
    VK_CHECK(vkQueueSubmit2(device.queue, 1, &submit, fence));
}

VkCommandBuffer beginOneOff(const Device& device)
{
    VkCommandBuffer cmd;
    allocateCommandBuffers(device, 1, &cmd);
    beginCommands(cmd);
    return cmd;
}

void endOneOffAndWait(const Device& device, VkCommandBuffer cmd)
{
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkFence fence = createFence(device, false);
    submitCommands(device, cmd, fence);
    VK_CHECK(vkWaitForFences(device.device, 1, &fence, VK_TRUE, UINT64_MAX));
    vkDestroyFence(device.device, fence, nullptr);
    vkFreeCommandBuffers(device.device, device.commandPool, 1, &cmd);
}

} // namespace engine
