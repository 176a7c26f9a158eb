// Per frame: uploads, culling and level selection, the shadow pass, and the passes into the target.
#include "renderer_internal.h"
#include "look_at.h"
#include "sky_model.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstddef>

namespace engine {

using namespace detail;

void Renderer::recordUploads(VkCommandBuffer cmd, uint32_t slot)
{
    SlotBuffers& sb = slots_[slot];
    for (Buffer& b : sb.retired) // this slot's previous frame has finished (record()'s contract)
        destroyBuffer(device_, b);
    retireArenas();
    if (slot < setsStale_.size() && setsStale_[slot]) {
        writeDescriptors(slot, sb.uniforms, sb.instances); // the arenas were replaced (growArenas)
        setsStale_[slot] = false;
    }
    sb.retired = recordPendingUploads(cmd);
}

std::vector<Buffer> Renderer::recordPendingUploads(VkCommandBuffer cmd)
{
    std::vector<Buffer> staging;
    if (pendingUploads_.empty())
        return staging;
    for (PendingUpload& p : pendingUploads_) {
        if (p.source) {
            // An arena's live ranges into its replacement, after the uploads into it recorded above.
            VkMemoryBarrier2 written{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
            written.srcStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
            written.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
            written.dstStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
            written.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            dep.memoryBarrierCount = 1;
            dep.pMemoryBarriers = &written;
            vkCmdPipelineBarrier2(cmd, &dep);
            vkCmdCopyBuffer(cmd, p.source, p.destination, uint32_t(p.regions.size()), p.regions.data());
            continue;
        }
        VkBufferCopy region{0, p.offset, p.staging.size};
        vkCmdCopyBuffer(cmd, p.staging.buffer, p.destination, 1, &region);
        staging.push_back(p.staging);
    }
    pendingUploads_.clear();
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    // The fragment stage too: the leaves' fragment shaders read MeshInfo (a drawn leaf blade).
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dep);
    return staging;
}

VkDrawIndexedIndirectCommand Renderer::leafCommand(const MeshRange& r, uint32_t leaves, uint32_t instances,
                                                   uint32_t firstInstance) const
{
    // The first `leaves` of the mesh's (spread) leaves. Four vertices a leaf (gl_VertexIndex / 4 is the
    // leaf): a drawn blade's quad, six indices from the shared quad list; a look's blade one triangle,
    // three from the triangle list after it.
    if (r.hasLeafBlade)
        return {6 * leaves, instances, quadFirstIndex_, int32_t(4 * r.firstLeaf), firstInstance};
    return {3 * leaves, instances, quadFirstIndex_ + 6 * quadCapacity_, int32_t(4 * r.firstLeaf), firstInstance};
}

void Renderer::buildShadowDraws(uint32_t slot)
{
    // Every tree whose bounds reach the shadow region, at level 1, grouped by mesh, into this slot's
    // host-visible buffers (the slot's previous frame has finished).
    std::vector<shader::TreeInstance> gpu;
    std::vector<VkDrawIndexedIndirectCommand> bark;
    std::vector<VkDrawIndexedIndirectCommand> leaves;
    for (size_t o = 0; o < instanceOrder_.size();) {
        uint32_t mesh = instanceDescs_[instanceOrder_[o]].mesh;
        uint32_t first = uint32_t(gpu.size());
        for (; o < instanceOrder_.size() && instanceDescs_[instanceOrder_[o]].mesh == mesh; ++o) {
            uint32_t i = instanceOrder_[o];
            if (!meshes_[mesh].castsShadows)
                continue;
            const glm::vec4& sphere = instanceSpheres_[i];
            if (glm::length(glm::vec3(sphere) - shadowCentre_) > shadowRadius_ + sphere.w)
                continue;
            const TreeInstanceDesc& d = instanceDescs_[i];
            gpu.push_back({glm::vec4(d.position, d.scale), d.rotation, glm::vec4(d.barkColor, 0),
                           glm::vec4(kLod1LeafScale, float(mesh), 0, 0)});
        }
        uint32_t count = uint32_t(gpu.size()) - first;
        if (count == 0)
            continue;
        const MeshRange& r = meshes_[mesh];
        if (r.indexCount[kReducedBark] > 0)
            bark.push_back({r.indexCount[kReducedBark], count, r.firstIndex[kReducedBark], r.vertexOffset, first});
        if (r.leafCount[1] > 0 && !leafless(r.look, season_))
            leaves.push_back(leafCommand(r, r.leafCount[1], count, first));
    }
    SlotBuffers& sb = slots_[slot];
    bool replaced = ensureHostBuffer(device_, sb.shadowInstances, std::max<size_t>(gpu.size(), 1) * sizeof(gpu[0]),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensureHostBuffer(device_, sb.shadowBarkCommands, std::max<size_t>(bark.size(), 1) * sizeof(VkDrawIndexedIndirectCommand),
                     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    ensureHostBuffer(device_, sb.shadowLeafCommands, std::max<size_t>(leaves.size(), 1) * sizeof(VkDrawIndexedIndirectCommand),
                     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    std::memcpy(sb.shadowInstances.mapped, gpu.data(), gpu.size() * sizeof(gpu[0]));
    std::memcpy(sb.shadowBarkCommands.mapped, bark.data(), bark.size() * sizeof(VkDrawIndexedIndirectCommand));
    std::memcpy(sb.shadowLeafCommands.mapped, leaves.data(), leaves.size() * sizeof(VkDrawIndexedIndirectCommand));
    sb.shadowBarkCount = uint32_t(bark.size());
    sb.shadowLeafCount = uint32_t(leaves.size());
    if (replaced || !sb.shadowSetWritten) {
        writeDescriptors(options_.framesInFlight + slot, sb.uniforms, sb.shadowInstances);
        sb.shadowSetWritten = true;
    }
}

namespace {

bool inFrustum(const glm::vec4 planes[6], const glm::vec4& sphere)
{
    for (int p = 0; p < 6; ++p)
        if (glm::dot(glm::vec3(planes[p]), glm::vec3(sphere)) + planes[p].w <= -sphere.w)
            return false;
    return true;
}

uint64_t drawnKey(uint32_t level, uint32_t mesh, uint32_t instance)
{
    return uint64_t(level) << 60 | uint64_t(mesh) << 32 | instance;
}

} // namespace

void Renderer::selectGroundCover(const glm::vec4 planes[6], const Camera& camera, float k, std::vector<Drawn>& drawn) const
{
    // Ground cover thinned with distance to about a constant number of tufts on screen (a fraction
    // (pixels / coverFullPixels)^2, by each tuft's fixed rank), the kept ones grown to keep the cover,
    // up to kCoverMaxGrowth; level 0 near, else an impostor. A tile is culled as one, and since its
    // tufts are in rank order the walk stops at the first rank above what its nearest point keeps.
    const float full = options_.coverFullPixels;
    for (const CoverTile& tile : coverTiles_) {
        if (!inFrustum(planes, tile.sphere))
            continue;
        const float nearest = std::max(glm::length(glm::vec3(tile.sphere) - camera.position) - tile.sphere.w, 0.1f);
        const float most = tile.height * k / nearest;
        const float keepAtMost = std::min((most / full) * (most / full), 1.0f);
        for (uint32_t j = tile.first; j < tile.first + tile.count; ++j) {
            const uint32_t c = coverTileOrder_[j];
            if (coverRank_[c] >= keepAtMost)
                break;
            const uint32_t i = treeInstanceCount_ + c;
            const glm::vec4& s = instanceSpheres_[i];
            if (!inFrustum(planes, s))
                continue;
            const float distance = std::max(glm::length(glm::vec3(s) - camera.position) - s.w, 0.1f);
            const float pixels = instanceHeights_[i] * k / distance;
            const float f = std::min((pixels / full) * (pixels / full), 1.0f);
            if (coverRank_[c] >= f)
                continue;
            const uint32_t mesh = instanceDescs_[i].mesh;
            uint32_t level = forcedLod_ >= 0 ? uint32_t(forcedLod_) : pixels >= options_.lod1Pixels ? 0 : 2;
            if (level == 2 && meshes_[mesh].impostorCell < 0)
                level = 1;
            drawn.push_back({drawnKey(level, mesh, i), distance, pixels, std::min(1.0f / std::sqrt(f), kCoverMaxGrowth)});
        }
    }
}

void Renderer::emitDraws(std::span<const Drawn> drawn, float k)
{
    // A command per (level, mesh), the commands of a level sorted front to back so near trees fill the
    // depth buffer first and hide the fragments behind them (shading, not triangles, is what lavapipe
    // pays most for).
    std::vector<float> barkKey, leafKey;
    size_t g = 0;
    for (uint32_t level = 0; level < 3; ++level) {
        size_t barkStart = frameBark_.size(), leafStart = frameLeaves_.size();
        if (level == 2)
            impostorFirst_ = uint32_t(frameInstances_.size());
        while (g < drawn.size() && drawn[g].key >> 60 == level) {
            const uint64_t group = drawn[g].key >> 32; // level and mesh
            const uint32_t mesh = uint32_t(group) & 0x0fffffffu;
            const uint32_t first = uint32_t(frameInstances_.size());
            const MeshRange& r = meshes_[mesh];
            float nearest = INFINITY, leafPixels = 0, treePixels = 0;
            for (; g < drawn.size() && drawn[g].key >> 32 == group; ++g) {
                const Drawn& e = drawn[g];
                nearest = std::min(nearest, e.distance);
                treePixels = std::max(treePixels, e.pixels);
                const TreeInstanceDesc& d = instanceDescs_[uint32_t(e.key)];
                leafPixels = std::max(leafPixels, r.leafSize * d.scale * k / e.distance);
                // params.z = 1: ground cover, whose impostors take the shadow map (impostor.vert.glsl).
                frameInstances_.push_back({glm::vec4(d.position, d.scale * e.growth), d.rotation,
                                           glm::vec4(d.barkColor, d.highlighted ? 1.0f : 0.0f),
                                           glm::vec4(1.0f, float(mesh), r.groundCover ? 1.0f : 0.0f, 0)});
            }
            const uint32_t count = uint32_t(frameInstances_.size()) - first;
            (r.groundCover ? lodStats_.groundCover : lodStats_.instances[level]) += count;
            // Leaves thinned with distance (and grown to keep the crown's cover), so that no card is
            // drawn much smaller than kMinLeafPixels: level 0 draws all to a quarter of them, level 1
            // a quarter to a sixteenth. The group's largest leaves on screen decide for all of it.
            uint32_t leaves = 0;
            if (level < 2 && r.leafCount[0] > 0 && !leafless(r.look, season_)) { // bare in winter: none
                float cover = (leafPixels / kMinLeafPixels) * (leafPixels / kMinLeafPixels);
                float fraction = level == 0 ? std::clamp(cover, 1.0f / kLod1LeafDivisor, 1.0f)
                                            : std::clamp(cover, kMinLeafFraction, 1.0f / kLod1LeafDivisor);
                leaves = std::clamp(uint32_t(std::ceil(float(r.leafCount[0]) * fraction)), 1u, r.leafCount[0]);
                float leafScale = std::sqrt(float(r.leafCount[0]) / float(leaves));
                for (uint32_t j = first; j < first + count; ++j)
                    frameInstances_[j].params.x = leafScale;
            }
            if (level == 2) {
                lodStats_.triangles[2] += 2ull * count;
                continue;
            }
            // Bark: level 1 draws the reduced mesh; level 0 the near one while its error (a fraction of
            // the tree's size) is under two pixels on screen (trees up to 2000 px tall), else the full
            // mesh.
            uint32_t bark = level == 1 ? kReducedBark : treePixels * kNearBarkError <= 2.0f ? kNearBark : kFullBark;
            if (bark == kNearBark && r.indexCount[kNearBark] == 0)
                bark = kFullBark; // regrown during an edit: no near level (quickSimplifiedBark)
            if (r.indexCount[bark] > 0) {
                frameBark_.push_back({r.indexCount[bark], count, r.firstIndex[bark], r.vertexOffset, first});
                barkKey.push_back(nearest);
            }
            if (leaves > 0) {
                lodStats_.leaves[level] += uint64_t(leaves) * count;
                frameLeaves_.push_back(leafCommand(r, leaves, count, first));
                leafKey.push_back(nearest);
            }
            lodStats_.triangles[level] += (uint64_t(r.indexCount[bark] / 3) + 2ull * leaves) * count;
        }
        sortByKey(frameBark_, barkKey, barkStart);
        sortByKey(frameLeaves_, leafKey, leafStart);
    }
}

void Renderer::cullAndSelect(const Camera& camera, float aspect, uint32_t viewportHeight, uint32_t slot)
{
    glm::vec4 planes[6];
    frustumPlanes(viewProjection(camera, aspect), planes);
    // Pixels per metre at distance 1: a tree h metres tall at distance d is h * k / d pixels.
    const float k = 0.5f * float(viewportHeight) / std::tan(0.5f * camera.fovY);

    frameInstances_.clear();
    frameBark_.clear();
    frameLeaves_.clear();
    lodStats_ = LodStats{};
    // The trees (instanceOrder_ begins with them: their meshes come before the ground cover's), then
    // the ground cover's tiles.
    std::vector<Drawn> drawn;
    for (size_t o = 0; o < treeInstanceCount_; ++o) {
        const uint32_t i = instanceOrder_[o];
        const glm::vec4& s = instanceSpheres_[i];
        if (!inFrustum(planes, s)) {
            lodStats_.culled++;
            continue;
        }
        const float distance = std::max(glm::length(glm::vec3(s) - camera.position) - s.w, 0.1f);
        const float pixels = instanceHeights_[i] * k / distance;
        const uint32_t mesh = instanceDescs_[i].mesh;
        uint32_t level = pixels >= options_.lod0Pixels ? 0 : pixels >= options_.lod1Pixels ? 1 : 2;
        if (forcedLod_ >= 0)
            level = uint32_t(forcedLod_);
        if (level == 2 && meshes_[mesh].impostorCell < 0)
            level = 1;
        drawn.push_back({drawnKey(level, mesh, i), distance, pixels, 1.0f});
    }
    selectGroundCover(planes, camera, k, drawn);
    // Level order, grouped by mesh within a level, instances in index order within a mesh.
    std::sort(drawn.begin(), drawn.end(), [](const Drawn& a, const Drawn& b) { return a.key < b.key; });
    emitDraws(drawn, k);
    impostorCount_ = uint32_t(frameInstances_.size()) - impostorFirst_;
    barkCount_ = uint32_t(frameBark_.size());
    leafCount_ = uint32_t(frameLeaves_.size());

    SlotBuffers& sb = slots_[slot];
    if (ensureHostBuffer(device_, sb.instances, std::max<size_t>(frameInstances_.size(), 1) * sizeof(shader::TreeInstance),
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT))
        writeDescriptors(slot, sb.uniforms, sb.instances);
    ensureHostBuffer(device_, sb.barkCommands, std::max<size_t>(frameBark_.size(), 1) * sizeof(VkDrawIndexedIndirectCommand),
                     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    ensureHostBuffer(device_, sb.leafCommands, std::max<size_t>(frameLeaves_.size(), 1) * sizeof(VkDrawIndexedIndirectCommand),
                     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    std::memcpy(sb.instances.mapped, frameInstances_.data(), frameInstances_.size() * sizeof(shader::TreeInstance));
    std::memcpy(sb.barkCommands.mapped, frameBark_.data(), frameBark_.size() * sizeof(VkDrawIndexedIndirectCommand));
    std::memcpy(sb.leafCommands.mapped, frameLeaves_.data(), frameLeaves_.size() * sizeof(VkDrawIndexedIndirectCommand));
}

void Renderer::drawTrees(VkCommandBuffer cmd, VkBuffer barkCommands, uint32_t barkCount, VkBuffer leafCommands,
                         uint32_t leafCount, uint32_t pass)
{
    shader::DrawConstants constants{pass, 0, 0, 0, glm::mat4(1)};
    vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(constants), &constants);
    // One index buffer for both: the bark's indices and, after them, the leaf quads'.
    vkCmdBindIndexBuffer(cmd, barkIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
    if (barkCount > 0) {
        bindPipeline(cmd, pass == shader::kPassShadow ? kBarkShadowPipeline : kBarkPipeline);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &barkVertices_.buffer, &offset);
        vkCmdDrawIndexedIndirect(cmd, barkCommands, 0, barkCount, sizeof(VkDrawIndexedIndirectCommand));
    }
    if (leafCount > 0) {
        bindPipeline(cmd, pass == shader::kPassShadow ? kLeafShadowPipeline : kLeafPipeline);
        vkCmdDrawIndexedIndirect(cmd, leafCommands, 0, leafCount, sizeof(VkDrawIndexedIndirectCommand));
    }
}

void Renderer::renderShadowMap(VkCommandBuffer cmd, uint32_t slot)
{
    // An orthographic sun camera around the shadow region.
    const SlotBuffers& sb = slots_[slot];
    glm::vec3 centre = shadowCentre_;
    float radius = std::max(shadowRadius_, 1.0f);
    glm::vec3 sun = lighting_.sunDirection;
    glm::mat4 view = glm::lookAt(centre + sun * radius * 2.0f, centre, viewUp(-sun, glm::vec3(0, 1, 0)));
    glm::mat4 proj = glm::ortho(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
    lightViewProj_ = proj * view;

    VkImageMemoryBarrier2 toWrite = imageBarrier(
        shadowMap_.image, VK_IMAGE_ASPECT_DEPTH_BIT, kShadowReaders,
        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
        shadowInitialized_ ? VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED, kFragmentTests,
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    pipelineBarrier(cmd, &toWrite, 1);

    const VkExtent2D extent{shadowMap_.width, shadowMap_.height};
    beginRendering(cmd, {.depth = shadowMap_.view, .storeDepth = true, .extent = extent});
    if (lighting_.shadows) {
        setViewportAndScissor(cmd, {{0, 0}, extent});
        vkCmdSetDepthBias(cmd, 1.5f, 0.0f, 2.0f);
        drawTrees(cmd, sb.shadowBarkCommands.buffer, sb.shadowBarkCount, sb.shadowLeafCommands.buffer,
                  sb.shadowLeafCount, shader::kPassShadow);
    }
    vkCmdEndRendering(cmd);

    VkImageMemoryBarrier2 toRead = imageBarrier(
        shadowMap_.image, VK_IMAGE_ASPECT_DEPTH_BIT, kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kShadowReaders,
        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    pipelineBarrier(cmd, &toRead, 1);
    shadowInitialized_ = true;
    shadowDirty_ = false;
}

void Renderer::windAndSkyUniforms(shader::FrameUniforms& u) const
{
    // Zero unless on: strength 0 gives the same uniforms, and so the same pixels, as no wind.
    const WindDesc& w = lighting_.wind;
    if (w.strength > 0) {
        glm::vec2 d = glm::length(w.direction) > 1e-6f ? glm::normalize(w.direction) : glm::vec2(0, 1);
        u.wind = glm::vec4(d, w.strength, float(time_));
        u.gusts = glm::vec4(w.gusts, w.gustSpeed, 1.0f / std::max(w.gustLength, 1e-3f), options_.windShadowHz > 0 ? 1.0f : 0.0f);
    }
    if (lighting_.skyModel) {
        const PerezSky sky = perezSky(lighting_.sunDirection, lighting_.turbidity);
        for (int k = 0; k < 5; ++k)
            u.skyPerez[k] = sky.perez[k];
        u.skyZenithYxy = sky.zenithYxy;
    }
}

shader::FrameUniforms Renderer::frameUniforms(const Camera& camera, float aspect, uint32_t viewportHeight) const
{
    shader::FrameUniforms u{};
    u.viewProj = viewProjection(camera, aspect);
    u.inverseViewProj = glm::inverse(u.viewProj);
    u.lightViewProj = lightViewProj_;
    const auto [right, up] = viewAxes(camera.forward, camera.up);
    u.cameraPosition = glm::vec4(camera.position, 0);
    u.cameraRight = glm::vec4(right, float(uint32_t(lighting_.leafMode)));
    u.cameraUp = glm::vec4(up, 0);
    u.sunDirection = glm::vec4(lighting_.sunDirection, lighting_.shadows ? 1.0f : 0.0f);
    u.sunColor = glm::vec4(lighting_.sunColor, 0);
    u.skyHorizon = glm::vec4(lighting_.skyHorizon, lighting_.fogDensity);
    u.skyZenith = glm::vec4(lighting_.skyZenith, 0);
    u.shadowParams = glm::vec4(1.0f / float(shadowMap_.width), 0.0005f, 0, 0);
    u.atlasParams = glm::vec4(float(atlasPerRow_), float(atlasRows_), float(cellHeight_), float(viewportHeight));
    u.season = glm::vec4(season_.fresh, season_.autumn, season_.dropped, season_.winter);
    windAndSkyUniforms(u);
    return u;
}

FrameStats Renderer::record(VkCommandBuffer cmd, const RenderTarget& target, const Camera& camera, uint32_t slot)
{
    FrameStats stats;
    SlotBuffers& sb = slots_[slot];
    const float aspect = float(target.width) / float(std::max(target.height, 1u));
    recordUploads(cmd, slot);
    cullAndSelect(camera, aspect, target.height, slot);

    // The shadow pass, when due, sets the light matrix; the uniforms written below (before submission)
    // hold it for every pass of this frame, the shadow set reading the same slot's buffer.
    // The shadow map covers a region around where the camera looks (the whole scene when it is
    // small); it is re-rendered when geometry or the sun changed or the camera left the region's core.
    {
        glm::vec3 sceneCentre = 0.5f * (sceneMin_ + sceneMax_);
        float sceneRadius = 0.5f * glm::length(sceneMax_ - sceneMin_);
        glm::vec3 centre = sceneCentre;
        float radius = sceneRadius;
        if (sceneRadius > kShadowRadius) {
            glm::vec3 ahead = camera.forward;
            ahead.y = 0;
            float al = glm::length(ahead);
            centre = camera.position + (al > 1e-4f ? ahead / al : glm::vec3(0)) * (0.5f * kShadowRadius);
            radius = kShadowRadius;
        }
        if (glm::length(centre - shadowCentre_) > 0.25f * radius || radius != shadowRadius_)
            shadowDirty_ = true;
        // Shadows that follow the wind's sway: re-rendered at each windShadowHz tick of the animation time.
        if (lighting_.wind.strength > 0 && options_.windShadowHz > 0) {
            const int64_t tick = int64_t(std::floor(time_ * double(options_.windShadowHz)));
            shadowDirty_ = shadowDirty_ || tick != windShadowTick_;
            windShadowTick_ = tick;
        }
        if (shadowDirty_) {
            shadowCentre_ = centre;
            shadowRadius_ = radius;
        }
    }
    if (shadowDirty_ || !shadowInitialized_) {
        buildShadowDraws(slot);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1,
                                &sets_[options_.framesInFlight + slot], 0, nullptr);
        renderShadowMap(cmd, slot);
        stats.shadowRendered = true;
        stats.drawCalls += (slots_[slot].shadowBarkCount > 0) + (slots_[slot].shadowLeafCount > 0);
    }
    shader::FrameUniforms u = frameUniforms(camera, aspect, target.height);
    std::memcpy(sb.uniforms.mapped, &u, sizeof(u));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &sets_[slot], 0, nullptr);

    VkImageMemoryBarrier2 before[2] = {
        imageBarrier(target.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                     target.colorLayoutBefore, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
        imageBarrier(target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, kFragmentTests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, kFragmentTests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
    pipelineBarrier(cmd, before, 2);

    // No colour clear: the sky's grid covers every pixel the scene leaves at the far plane.
    const VkExtent2D extent{target.width, target.height};
    beginRendering(cmd, {.color = target.colorView, .depth = target.depthView, .extent = extent});
    setViewportAndScissor(cmd, {{0, 0}, extent});

    shader::DrawConstants constants{shader::kPassMain, 0, 0, 0, glm::mat4(1)};
    vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(constants), &constants);
    drawTrees(cmd, sb.barkCommands.buffer, barkCount_, sb.leafCommands.buffer, leafCount_, shader::kPassMain);
    stats.drawCalls += (barkCount_ > 0) + (leafCount_ > 0);
    if (impostorCount_ > 0) {
        bindPipeline(cmd, kImpostorPipeline);
        vkCmdDraw(cmd, 6, impostorCount_, 0, impostorFirst_);
        stats.drawCalls++;
    }
    stats.triangles += lodStats_.triangles[0] + lodStats_.triangles[1] + lodStats_.triangles[2];
    // The terrain after the trees (and the sky last): what the trees cover fails the depth test before
    // it is shaded.
    if (terrainIndexCount_ > 0) {
        shader::DrawConstants terrainConstants{shader::kPassMain, 0, 0, 0, glm::mat4(1)};
        vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(terrainConstants), &terrainConstants);
        bindPipeline(cmd, kTerrainPipeline);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &terrainVertices_.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, terrainIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, terrainIndexCount_, 1, 0, 0, 0);
        stats.drawCalls++;
        stats.triangles += terrainIndexCount_ / 3;
    }

    bindPipeline(cmd, kSkyPipeline);
    vkCmdDraw(cmd, 6 * shader::kSkyColumns * shader::kSkyRows, 1, 0, 0);
    stats.drawCalls++;

    if (backdropVisible_ && overlaysVisible_) {
        shader::DrawConstants c{shader::kPassBackdrop, 0, 0, 0, backdropCorners_};
        vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(c), &c);
        bindPipeline(cmd, kBackdropPipeline);
        vkCmdDraw(cmd, 6, 1, 0, 0);
        stats.drawCalls++;
    }

    if (overlaysVisible_ && sb.lineCount > 0) {
        bindPipeline(cmd, kLinePipeline);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &sb.lines.buffer, &offset);
        vkCmdDraw(cmd, sb.lineCount, 1, 0, 0);
        stats.drawCalls++;
    }
    vkCmdEndRendering(cmd);

    if (target.colorLayoutAfter != VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL) {
        VkPipelineStageFlags2 dstStage = target.colorLayoutAfter == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL
                                             ? VK_PIPELINE_STAGE_2_TRANSFER_BIT
                                             : VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT;
        VkAccessFlags2 dstAccess =
            target.colorLayoutAfter == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL ? VK_ACCESS_2_TRANSFER_READ_BIT : 0;
        VkImageMemoryBarrier2 after = imageBarrier(
            target.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, dstStage, dstAccess,
            target.colorLayoutAfter);
        pipelineBarrier(cmd, &after, 1);
    }
    return stats;
}

} // namespace engine
