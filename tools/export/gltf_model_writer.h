// The glTF model being written: one buffer that every array is appended to (one bufferView each,
// 4-byte aligned), and the accessors, textures, samplers, meshes and nodes over it. gltf_export.cpp
// builds trees and forests with it.
#pragma once

#include "engine/textures/texture_gen.h"

#include <tiny_gltf.h>

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <limits>
#include <string>
#include <span>
#include <vector>

namespace sylva::gltf {

// Appends data to the model's one buffer: one bufferView per array, 4-byte aligned, accessors over them.
class ModelWriter {
public:
    explicit ModelWriter(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

    size_t bufferSize() const { return model_.buffers[0].data.size(); }

    int addView(const void* bytes, size_t size, int target)
    {
        std::vector<unsigned char>& data = model_.buffers[0].data;
        data.resize((data.size() + 3) & ~size_t(3), 0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = data.size();
        view.byteLength = size;
        view.target = target;
        const auto* p = static_cast<const unsigned char*>(bytes);
        data.insert(data.end(), p, p + size);
        model_.bufferViews.push_back(std::move(view));
        return int(model_.bufferViews.size() - 1);
    }

    int addAccessor(int view, int componentType, int type, size_t count, bool normalized = false,
                    std::vector<double> minValues = {}, std::vector<double> maxValues = {})
    {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.byteOffset = 0;
        a.componentType = componentType;
        a.type = type;
        a.count = count;
        a.normalized = normalized;
        a.minValues = std::move(minValues);
        a.maxValues = std::move(maxValues);
        model_.accessors.push_back(std::move(a));
        return int(model_.accessors.size() - 1);
    }

    // Float3 data; with bounds, the accessor's min/max are the data's exact per-component extremes.
    int addVec3(const std::vector<glm::vec3>& v, int target, bool bounds)
    {
        int view = addView(v.data(), v.size() * sizeof(glm::vec3), target);
        if (!bounds)
            return addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size());
        glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
        for (const glm::vec3& p : v) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        return addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size(), false,
                           {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
    }

    int addVec2(const std::vector<glm::vec2>& v, int target)
    {
        int view = addView(v.data(), v.size() * sizeof(glm::vec2), target);
        return addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, v.size());
    }

    int addVec4(const std::vector<glm::vec4>& v, int target)
    {
        int view = addView(v.data(), v.size() * sizeof(glm::vec4), target);
        return addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, v.size());
    }

    int addColors(const std::vector<uint8_t>& rgba)
    {
        int view = addView(rgba.data(), rgba.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
        return addAccessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, rgba.size() / 4, true);
    }

    int addIndices(std::span<const uint32_t> indices)
    {
        int view = addView(indices.data(), indices.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        return addAccessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
    }

    int addPngTexture(const std::string& name, const engine::Image& image, int sampler)
    {
        std::vector<uint8_t> png = engine::encodePng(image);
        if (png.empty())
            return -1;
        tinygltf::Image img;
        img.name = name;
        img.mimeType = "image/png";
        img.bufferView = addView(png.data(), png.size(), 0);
        model_.images.push_back(std::move(img));
        tinygltf::Texture texture;
        texture.name = name;
        texture.sampler = sampler;
        texture.source = int(model_.images.size() - 1);
        model_.textures.push_back(std::move(texture));
        return int(model_.textures.size() - 1);
    }

    int addSampler(int wrapS, int wrapT)
    {
        tinygltf::Sampler s;
        s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
        s.wrapS = wrapS;
        s.wrapT = wrapT;
        model_.samplers.push_back(s);
        return int(model_.samplers.size() - 1);
    }

    int addMesh(std::string name, tinygltf::Primitive primitive)
    {
        tinygltf::Mesh mesh;
        mesh.name = std::move(name);
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        mesh.primitives.push_back(std::move(primitive));
        model_.meshes.push_back(std::move(mesh));
        return int(model_.meshes.size() - 1);
    }

    int addNode(tinygltf::Node node)
    {
        model_.nodes.push_back(std::move(node));
        return int(model_.nodes.size() - 1);
    }

    tinygltf::Node& node(int index) { return model_.nodes[size_t(index)]; }

private:
    tinygltf::Model& model_;
};

} // namespace sylva::gltf
