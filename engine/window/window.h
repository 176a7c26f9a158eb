// The windowed front end: a GLFW window with a Vulkan swapchain, frames in flight, a Dear ImGui pass
// and screenshots. The app (tools/view/) owns the scene and turns input into camera moves.
//
// Dear ImGui 1.86 has no dynamic-rendering path, so its pass is a classic render pass that loads the
// frame the renderer drew (docs/build.md) and leaves it ready to present.
#pragma once

#include "renderer.h"
#include "swapchain.h"
#include "vk/device.h"

#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace engine {

struct WindowOptions {
    int width = 1280;
    int height = 720;
    std::string title = "Sylva";
    DeviceOptions device; // instance extensions and the swapchain are added by the window
};

class Window {
public:
    // True when a window with a Vulkan surface can be opened (GLFW initialises, so a display is there,
    // and reports Vulkan surface support).
    static bool displayAvailable();

    explicit Window(const WindowOptions& options);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    const Device& device() const { return device_; }
    VkFormat colorFormat() const { return format_; }
    uint32_t framesInFlight() const { return kFramesInFlight; }
    bool shouldClose() const;
    void requestClose();

    struct Frame {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        RenderTarget target;   // colour ends in COLOR_ATTACHMENT_OPTIMAL for the UI pass
        uint32_t slot = 0;     // frame-in-flight slot for the renderer's per-frame data
        uint32_t imageIndex = 0;
    };

    // Polls events, waits for the slot's previous frame and acquires an image. Returns false when the
    // window has no area (minimized or 0 x 0): the caller skips drawing this iteration.
    bool beginFrame(Frame& frame);
    // Starts a Dear ImGui frame (call between beginFrame and endFrame, then build widgets).
    void beginUi();
    // Optionally copies the rendered scene (before the UI) for a screenshot, draws the UI, submits and
    // presents. When `screenshot` is given it receives RGBA8 pixels (alpha 255) after the GPU finished.
    void endFrame(Frame& frame, bool drawUi, std::vector<uint8_t>* screenshot = nullptr);
    // Blocks until the device has finished everything submitted (to time a frame's completion).
    void waitIdle() const;

    uint32_t width() const { return swapchain_.width; }
    uint32_t height() const { return swapchain_.height; }

private:
    static constexpr uint32_t kFramesInFlight = 2;

    void createSizeDependent();
    void destroySizeDependent();
    void recreateSwapchain();

    GLFWwindow* window_ = nullptr;
    Device device_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    Swapchain swapchain_;
    std::vector<GpuImage> depth_; // per frame slot
    VkRenderPass uiPass_ = VK_NULL_HANDLE;
    std::vector<VkFramebuffer> framebuffers_;
    VkDescriptorPool uiPool_ = VK_NULL_HANDLE;

    VkCommandBuffer cmds_[kFramesInFlight] = {};
    VkFence fences_[kFramesInFlight] = {};
    VkSemaphore acquired_[kFramesInFlight] = {};
    std::vector<VkSemaphore> rendered_; // per swapchain image
    uint32_t slot_ = 0;
    bool resized_ = false;
    Buffer screenshotBuffer_;
};

} // namespace engine
