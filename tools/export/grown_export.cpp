// The program's side of export: the grown scene as the glTF writer's input (one template per grown
// tree, one placement per tree still in the scene), and writing the file atomically, refusing anything
// but a regular file.
#include "export/gltf_export.h"
#include "grown/render_scene.h"

namespace sylva {

ExportInput makeExportInput(const GrownScene& grown, const TerrainMesh* terrain)
{
    ExportInput input;
    input.terrain = terrain;
    input.season = sceneSeason(grown.scene);
    const size_t none = grown.trees.size();
    std::vector<size_t> firstTree(grown.results.size(), none);
    for (size_t i = 0; i < grown.trees.size(); ++i)
        if (firstTree[grown.resultOfTree[i]] == none)
            firstTree[grown.resultOfTree[i]] = i;
    for (size_t k = 0; k < grown.results.size(); ++k) {
        ExportTemplate t;
        t.tree = &grown.results[k];
        if (firstTree[k] == none) {
            t.name = "template " + std::to_string(k);
        } else {
            const scene::ExpandedTree& first = grown.trees[firstTree[k]];
            t.species = first.species;
            t.look = treeLook(grown.scene, first);
            if (first.variant >= 0 && !first.species.empty())
                t.name = first.species + " variant " + std::to_string(first.variant);
            else
                t.name = "tree " + std::to_string(first.id) + (first.species.empty() ? "" : " (" + first.species + ")");
        }
        scene::Vec3 color = scene::Bark{}.color;
        if (const scene::Species* species = scene::findSpecies(grown.scene, t.species))
            color = species->bark.color;
        t.barkColor = glm::vec3(float(color[0]), float(color[1]), float(color[2]));
        input.templates.push_back(std::move(t));
    }
    for (size_t i = 0; i < grown.trees.size(); ++i) {
        const scene::ExpandedTree& tree = grown.trees[i];
        if (tree.scale <= 0)
            continue; // deleted in the window: LiveForest keeps its entry and hides it by its scale
        ExportPlacement p;
        p.id = tree.id;
        p.species = tree.species;
        p.templateIndex = grown.resultOfTree[i];
        p.position = tree.position;
        p.rotation = tree.rotation;
        p.scale = tree.scale;
        input.trees.push_back(std::move(p));
    }
    return input;
}

scene::WriteResult writeExportFile(const std::filesystem::path& path, std::span<const uint8_t> bytes,
                                   const scene::AtomicWriteOptions& options)
{
    std::string_view view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return scene::writeFileAtomic(path, view, options);
}

} // namespace sylva
