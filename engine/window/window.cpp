#include "window.h"

#include "vk/vk_check.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <cstdio>
#include <cstring>

namespace engine {

namespace {

void checkImGuiVk(VkResult result)
{
    if (result != VK_SUCCESS)
        throwVulkanError(result, "Dear ImGui Vulkan backend", __FILE__, __LINE__);
}

void onGlfwError(int code, const char* message) { std::fprintf(stderr, "glfw error %d: %s\n", code, message); }

} // namespace

bool Window::displayAvailable()
{
    glfwSetErrorCallback(nullptr);
    if (!glfwInit())
        return false;
    bool ok = glfwVulkanSupported() == GLFW_TRUE;
    glfwTerminate();
    return ok;
}

Window::Window(const WindowOptions& options)
{
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
        throw VulkanError("cannot open a window: GLFW found no display");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw VulkanError("cannot open a window: glfwCreateWindow failed");
    }
    // Sticky keys and buttons: a press that is released before the next poll (a quick tap, or
    // xdotool) still reads as pressed once.
    glfwSetInputMode(window_, GLFW_STICKY_KEYS, GLFW_TRUE);
    glfwSetInputMode(window_, GLFW_STICKY_MOUSE_BUTTONS, GLFW_TRUE);
    glfwSetWindowUserPointer(window_, this);
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) {
        static_cast<Window*>(glfwGetWindowUserPointer(w))->resized_ = true;
    });

    DeviceOptions deviceOptions = options.device;
    uint32_t extensionCount = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&extensionCount);
    for (uint32_t i = 0; i < extensionCount; ++i)
        deviceOptions.instanceExtensions.push_back(extensions[i]);
    deviceOptions.swapchain = true;
    device_ = createDevice(deviceOptions);
    VK_CHECK(glfwCreateWindowSurface(device_.instance, window_, nullptr, &surface_));
    VkBool32 presentable = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device_.physical, device_.queueFamily, surface_, &presentable));
    if (!presentable)
        throw VulkanError("the chosen device cannot present to this window (" + device_.name + ")");
    format_ = chooseSwapchainFormat(device_, surface_);

    allocateCommandBuffers(device_, kFramesInFlight, cmds_);
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        fences_[i] = createFence(device_, true);
        VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VK_CHECK(vkCreateSemaphore(device_.device, &sem, nullptr, &acquired_[i]));
    }

    // The UI pass: loads what the renderer drew and leaves it ready to present.
    VkAttachmentDescription color{};
    color.format = format_;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    VkSubpassDependency dependency{};
    dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
    dependency.dstSubpass = 0;
    dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT;
    dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo passInfo{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    passInfo.attachmentCount = 1;
    passInfo.pAttachments = &color;
    passInfo.subpassCount = 1;
    passInfo.pSubpasses = &subpass;
    passInfo.dependencyCount = 1;
    passInfo.pDependencies = &dependency;
    VK_CHECK(vkCreateRenderPass(device_.device, &passInfo, nullptr, &uiPass_));

    int fbWidth = 0, fbHeight = 0;
    glfwGetFramebufferSize(window_, &fbWidth, &fbHeight);
    if (!createSwapchain(device_, surface_, format_, uint32_t(fbWidth), uint32_t(fbHeight), swapchain_))
        throw VulkanError("the new window has no area");
    createSizeDependent();

    VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = 16;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    VK_CHECK(vkCreateDescriptorPool(device_.device, &poolInfo, nullptr, &uiPool_));

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window_, true);
    ImGui_ImplVulkan_InitInfo init{};
    init.Instance = device_.instance;
    init.PhysicalDevice = device_.physical;
    init.Device = device_.device;
    init.QueueFamily = device_.queueFamily;
    init.Queue = device_.queue;
    init.DescriptorPool = uiPool_;
    init.MinImageCount = 2;
    init.ImageCount = uint32_t(swapchain_.images.size());
    init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    init.CheckVkResultFn = checkImGuiVk;
    ImGui_ImplVulkan_Init(&init, uiPass_);
    submitAndWait(device_, [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Window::~Window()
{
    VK_CHECK_TEARDOWN(vkDeviceWaitIdle(device_.device));
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    destroySizeDependent();
    destroySwapchain(device_, swapchain_);
    destroyBuffer(device_, screenshotBuffer_);
    vkDestroyDescriptorPool(device_.device, uiPool_, nullptr);
    vkDestroyRenderPass(device_.device, uiPass_, nullptr);
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        vkDestroyFence(device_.device, fences_[i], nullptr);
        vkDestroySemaphore(device_.device, acquired_[i], nullptr);
    }
    vkFreeCommandBuffers(device_.device, device_.commandPool, kFramesInFlight, cmds_);
    vkDestroySurfaceKHR(device_.instance, surface_, nullptr);
    destroyDevice(device_);
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

void Window::createSizeDependent()
{
    depth_.resize(kFramesInFlight);
    for (GpuImage& d : depth_)
        d = createImage(device_, {swapchain_.width, swapchain_.height, VK_FORMAT_D32_SFLOAT,
                                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 1});
    framebuffers_.resize(swapchain_.images.size());
    for (size_t i = 0; i < framebuffers_.size(); ++i) {
        VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fb.renderPass = uiPass_;
        fb.attachmentCount = 1;
        fb.pAttachments = &swapchain_.views[i];
        fb.width = swapchain_.width;
        fb.height = swapchain_.height;
        fb.layers = 1;
        VK_CHECK(vkCreateFramebuffer(device_.device, &fb, nullptr, &framebuffers_[i]));
    }
    rendered_.resize(swapchain_.images.size());
    for (VkSemaphore& s : rendered_) {
        VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VK_CHECK(vkCreateSemaphore(device_.device, &sem, nullptr, &s));
    }
}

void Window::destroySizeDependent()
{
    for (GpuImage& d : depth_)
        destroyImage(device_, d);
    for (VkFramebuffer fb : framebuffers_)
        vkDestroyFramebuffer(device_.device, fb, nullptr);
    framebuffers_.clear();
    for (VkSemaphore s : rendered_)
        vkDestroySemaphore(device_.device, s, nullptr);
    rendered_.clear();
}

void Window::recreateSwapchain()
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    if (w == 0 || h == 0)
        return; // minimized: try again next frame
    destroySizeDependent();
    if (!createSwapchain(device_, surface_, format_, uint32_t(w), uint32_t(h), swapchain_))
        return;
    createSizeDependent();
    resized_ = false;
}

bool Window::beginFrame(Frame& frame)
{
    glfwPollEvents();
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    if (w == 0 || h == 0)
        return false;
    if (resized_ || uint32_t(w) != swapchain_.width || uint32_t(h) != swapchain_.height || framebuffers_.empty())
        recreateSwapchain();
    if (framebuffers_.empty())
        return false;

    VK_CHECK(vkWaitForFences(device_.device, 1, &fences_[slot_], VK_TRUE, UINT64_MAX));
    uint32_t index = 0;
    VkResult acquired = VK_CHECK_SWAPCHAIN(
        vkAcquireNextImageKHR(device_.device, swapchain_.swapchain, UINT64_MAX, acquired_[slot_], VK_NULL_HANDLE, &index));
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        recreateSwapchain();
        return false;
    }
    VK_CHECK(vkResetFences(device_.device, 1, &fences_[slot_]));

    VkCommandBuffer cmd = cmds_[slot_];
    beginCommands(cmd);

    frame.cmd = cmd;
    frame.slot = slot_;
    frame.imageIndex = index;
    frame.target.color = swapchain_.images[index];
    frame.target.colorView = swapchain_.views[index];
    frame.target.depth = depth_[slot_].image;
    frame.target.depthView = depth_[slot_].view;
    frame.target.width = swapchain_.width;
    frame.target.height = swapchain_.height;
    frame.target.colorLayoutBefore = VK_IMAGE_LAYOUT_UNDEFINED;
    frame.target.colorLayoutAfter = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    return true;
}

void Window::beginUi()
{
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void Window::waitIdle() const
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
}

void Window::endFrame(Frame& frame, bool drawUi, std::vector<uint8_t>* screenshot)
{
    VkCommandBuffer cmd = frame.cmd;
    const VkDeviceSize bytes = VkDeviceSize(swapchain_.width) * swapchain_.height * 4;
    if (screenshot) {
        if (screenshotBuffer_.size < bytes) {
            destroyBuffer(device_, screenshotBuffer_);
            screenshotBuffer_ = createBuffer(device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
        }
        VkImageMemoryBarrier2 toSrc = imageBarrier(
            frame.target.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        pipelineBarrier(cmd, &toSrc, 1);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {swapchain_.width, swapchain_.height, 1};
        vkCmdCopyImageToBuffer(cmd, frame.target.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, screenshotBuffer_.buffer,
                               1, &region);
        VkImageMemoryBarrier2 back = imageBarrier(
            frame.target.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
            VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
        pipelineBarrier(cmd, &back, 1);
    }

    ImGui::Render();
    VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    pass.renderPass = uiPass_;
    pass.framebuffer = framebuffers_[frame.imageIndex];
    pass.renderArea = {{0, 0}, {swapchain_.width, swapchain_.height}};
    vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
    if (drawUi)
        ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
    vkCmdEndRenderPass(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = acquired_[slot_];
    wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = rendered_[frame.imageIndex];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    submitCommands(device_, cmd, fences_[slot_], {&wait, &signal});

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &rendered_[frame.imageIndex];
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain_.swapchain;
    present.pImageIndices = &frame.imageIndex;
    VkResult presented = VK_CHECK_SWAPCHAIN(vkQueuePresentKHR(device_.queue, &present));
    if (presented != VK_SUCCESS)
        resized_ = true;

    if (screenshot) {
        VK_CHECK(vkWaitForFences(device_.device, 1, &fences_[slot_], VK_TRUE, UINT64_MAX));
        screenshot->resize(size_t(bytes));
        std::memcpy(screenshot->data(), screenshotBuffer_.mapped, size_t(bytes));
        bool bgra = format_ == VK_FORMAT_B8G8R8A8_SRGB || format_ == VK_FORMAT_B8G8R8A8_UNORM;
        for (size_t i = 0; i < screenshot->size(); i += 4) {
            if (bgra)
                std::swap((*screenshot)[i], (*screenshot)[i + 2]);
            (*screenshot)[i + 3] = 255;
        }
    }
    slot_ = (slot_ + 1) % kFramesInFlight;
}

} // namespace engine
