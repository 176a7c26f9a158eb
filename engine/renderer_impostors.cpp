// Impostors: every tree mesh captured at level 1 into its cell of the atlas, lit by the sun.
#include "renderer_internal.h"
#include "look_at.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstddef>

namespace engine {

using namespace detail;

void Renderer::captureImpostors()
{
    VK_CHECK(vkDeviceWaitIdle(device_.device)); // frames in flight may sample the atlas
    // Each mesh drawn once, at level 1, with an orthographic side view fitted to its bounds, lit by the
    // sun and without fog or shadows; the background stays transparent.
    shader::FrameUniforms u{};
    u.viewProj = glm::mat4(1);
    u.cameraPosition = glm::vec4(0, 0, -10000, 0);
    u.cameraRight = glm::vec4(-1, 0, 0, float(uint32_t(lighting_.leafMode)));
    u.cameraUp = glm::vec4(0, 1, 0, 0);
    u.sunDirection = glm::vec4(lighting_.sunDirection, 0);
    u.sunColor = glm::vec4(lighting_.sunColor, 0);
    u.skyHorizon = glm::vec4(lighting_.skyHorizon, 0);
    u.skyZenith = glm::vec4(lighting_.skyZenith, 0);
    u.season = glm::vec4(season_.fresh, season_.autumn, season_.dropped, season_.winter);
    std::memcpy(captureUniforms_.mapped, &u, sizeof(u));
    const uint32_t captureSet = 2 * options_.framesInFlight;
    writeDescriptors(captureSet, captureUniforms_, captureInstance_);

    GpuImage depth = createImage(device_, {impostorAtlas_.width, impostorAtlas_.height, VK_FORMAT_D32_SFLOAT,
                                           VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 1});
    submitAndWait(device_, [&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 before[2] = {
            imageBarrier(impostorAtlas_.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
            imageBarrier(depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_UNDEFINED,
                         kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                         VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
        pipelineBarrier(cmd, before, 2);
        beginRendering(cmd, {.color = impostorAtlas_.view, .clearColor = true, .depth = depth.view,
                             .extent = {impostorAtlas_.width, impostorAtlas_.height}});
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &sets_[captureSet], 0,
                                nullptr);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &barkVertices_.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, barkIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        for (const MeshRange& r : meshes_) {
            if (r.impostorCell < 0)
                continue;
            uint32_t col = uint32_t(r.impostorCell) % atlasPerRow_, row = uint32_t(r.impostorCell) / atlasPerRow_;
            const VkOffset2D cellOrigin{int32_t(col * cellWidth_), int32_t(row * cellHeight_)};
            setViewportAndScissor(cmd, {cellOrigin, {cellWidth_, cellHeight_}});
            // The same framing the impostor card uses: centred on the bounds, as wide as the wider
            // horizontal extent, from the base to the top; seen from -z.
            float halfWidth = 0.5f * std::max(r.boundsMax.x - r.boundsMin.x, r.boundsMax.z - r.boundsMin.z);
            glm::vec3 centre(0.5f * (r.boundsMin.x + r.boundsMax.x), 0, 0.5f * (r.boundsMin.z + r.boundsMax.z));
            float depthRange = 2.0f * halfWidth + 1.0f;
            const glm::vec3 eye = centre - glm::vec3(0, 0, depthRange);
            glm::mat4 view = glm::lookAt(eye, centre, viewUp(centre - eye, glm::vec3(0, 1, 0)));
            // Bottom and top swapped: Vulkan's framebuffer y points down (off-centre, so flipping
            // proj[1][1] alone would also need the translation flipped).
            glm::mat4 proj = glm::ortho(-halfWidth, halfWidth, r.boundsMax.y, r.boundsMin.y, 0.0f, 2.0f * depthRange);
            shader::DrawConstants c{shader::kPassCapture, uint32_t(&r - meshes_.data()), 0, 0, proj * view};
            vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(c), &c);
            // Ground cover is captured whole (capture instance 1): a tuft's few stems and leaves are its shape.
            const uint32_t bark = r.groundCover ? kFullBark : kReducedBark;
            const uint32_t leaves = r.groundCover ? r.leafCount[0] : r.leafCount[1];
            const uint32_t instance = r.groundCover ? 1 : 0;
            bindPipeline(cmd, kBarkCapturePipeline);
            if (r.indexCount[bark] > 0)
                vkCmdDrawIndexed(cmd, r.indexCount[bark], 1, r.firstIndex[bark], r.vertexOffset, instance);
            bindPipeline(cmd, kLeafCapturePipeline);
            if (leaves > 0) {
                VkDrawIndexedIndirectCommand quads = leafCommand(r, leaves, 1, instance);
                vkCmdDrawIndexed(cmd, quads.indexCount, 1, quads.firstIndex, quads.vertexOffset, instance);
            }
        }
        vkCmdEndRendering(cmd);
        // The background is transparent black, so the mips hold colour premultiplied by coverage
        // (impostor.frag.glsl divides it out).
        recordMipChain(cmd, impostorAtlas_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    });
    destroyImage(device_, depth);
}

} // namespace engine
