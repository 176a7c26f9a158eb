#include "grown/render_scene.h"

#include "grown/ground_cover.h"
#include "grown/ground_shade.h"
#include "grown/terrain_mesh.h"

#include "engine/sky_model.h"

#include "growth/bark_levels.h"
#include "growth/scene/scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sylva {

// growth's vertex and leaf layouts are the engine's, byte for byte: meshes go to the GPU uncopied.
static_assert(sizeof(growth::BarkVertex) == sizeof(engine::TreeVertex));
static_assert(offsetof(growth::BarkVertex, normal) == offsetof(engine::TreeVertex, normal));
static_assert(offsetof(growth::BarkVertex, uv) == offsetof(engine::TreeVertex, uv));
static_assert(growth::kSuggestion == engine::kSuggestionVertex);
static_assert(sizeof(growth::LeafInstance) == sizeof(engine::LeafCard));
static_assert(offsetof(growth::LeafInstance, size) == offsetof(engine::LeafCard, size));
static_assert(offsetof(growth::LeafInstance, orientation) == offsetof(engine::LeafCard, orientation));
static_assert(offsetof(growth::LeafInstance, color) == offsetof(engine::LeafCard, color));

namespace {

// uv carries what the ground's shading needs besides the position: canopy cover and altitude.
engine::MeshVertex terrainVertex(glm::vec3 p, glm::vec3 n, float forest, float altitude)
{
    engine::MeshVertex v;
    v.position = p;
    v.normal[0] = int8_t(std::lround(std::clamp(n.x, -1.0f, 1.0f) * 127.0f));
    v.normal[1] = int8_t(std::lround(std::clamp(n.y, -1.0f, 1.0f) * 127.0f));
    v.normal[2] = int8_t(std::lround(std::clamp(n.z, -1.0f, 1.0f) * 127.0f));
    v.normal[3] = 0;
    v.uv[0] = forest;
    v.uv[1] = altitude;
    return v;
}

} // namespace

engine::TreeMeshDesc meshDesc(const growth::TreeResult& r, engine::TreeLook look)
{
    // The renderer copies bytes; the layouts are asserted identical above.
    engine::TreeMeshDesc m;
    m.vertices = {reinterpret_cast<const engine::TreeVertex*>(r.bark.vertices.data()), r.bark.vertices.size()};
    m.vertexBox = {r.bark.box.origin, r.bark.box.extent};
    const growth::BarkMesh* bark = &r.bark;
    m.writeIndices = [bark](uint32_t* out) { growth::writeBarkIndices(bark->tubes, out); };
    m.impliedIndexCount = r.bark.indexCount();
    m.writeLevel = [bark](float error, std::vector<uint32_t>& out) { growth::barkLevelIndices(*bark, error, out); };
    m.leaves = {reinterpret_cast<const engine::LeafCard*>(r.leaves.data()), r.leaves.size()};
    m.leafBox = {r.leafBox.origin, r.leafBox.extent};
    if (r.leafBlade.size() == engine::kLeafBladeStations) // a sketched tree's drawn leaf shape
        m.leafBlade = r.leafBlade;
    m.boundsMin = r.boundsMin;
    m.boundsMax = r.boundsMax;
    m.look = look;
    return m;
}

// scene::SpeciesLook's values are the tree looks' first ones, in the same order.
static_assert(uint32_t(scene::SpeciesLook::Broadleaf) == uint32_t(engine::TreeLook::Broadleaf) &&
              uint32_t(scene::SpeciesLook::Birch) == uint32_t(engine::TreeLook::Birch) &&
              uint32_t(scene::SpeciesLook::Conifer) == uint32_t(engine::TreeLook::Conifer) &&
              uint32_t(scene::SpeciesLook::Poplar) == uint32_t(engine::TreeLook::Poplar));

engine::TreeLook treeLook(const scene::Scene& scene, const scene::ExpandedTree& tree)
{
    const scene::Species* s = tree.species.empty() ? nullptr : scene::findSpecies(scene, tree.species);
    return s && s->look ? engine::TreeLook(uint32_t(*s->look)) : engine::TreeLook::Broadleaf;
}

float sceneSeason(const scene::Scene& scene) { return float(scene.season.value_or(scene::kSummer)); }

namespace {

std::vector<engine::GroundCoverMeshDesc> coverMeshes(const GroundCover& cover)
{
    std::vector<engine::GroundCoverMeshDesc> meshes;
    for (const TuftMesh& m : cover.meshes)
        meshes.push_back({m.desc(), !m.vertices.empty()}); // shrubs (stems) cast shadows; grass does not
    return meshes;
}

} // namespace

void uploadGroundCover(const GrownScene& grown, engine::Renderer& renderer)
{
    GroundCover cover = makeGroundCover(grown);
    renderer.setGroundCover(coverMeshes(cover), cover.instances);
}

bool updateGroundCover(const GroundCover& cover, engine::Renderer& renderer)
{
    return renderer.updateGroundCover(coverMeshes(cover), cover.instances);
}

void uploadScene(const GrownScene& grown, engine::Renderer& renderer)
{
    uploadGroundCover(grown, renderer); // placed in the arenas by setTreeMeshes, after the trees
    // A result's look is its trees' species' (trees sharing a result share a species).
    std::vector<engine::TreeLook> looks(grown.results.size(), engine::TreeLook::Broadleaf);
    for (size_t i = 0; i < grown.trees.size(); ++i)
        looks[grown.resultOfTree[i]] = treeLook(grown.scene, grown.trees[i]);
    std::vector<engine::TreeMeshDesc> meshes(grown.results.size());
    for (size_t i = 0; i < grown.results.size(); ++i)
        meshes[i] = meshDesc(grown.results[i], looks[i]);
    // The season and the light before the meshes: both are in the impostors, which setTreeMeshes then
    // captures once (set after, the light captured them a second time: 0.8 s for the default forest).
    renderer.setSeason(sceneSeason(grown.scene));
    renderer.setLighting(sceneLighting(grown));
    renderer.setTreeMeshes(meshes);

    renderer.setInstances(sceneInstances(grown));
    uploadTerrain(grown, renderer);
}

void uploadTerrain(const GrownScene& grown, engine::Renderer& renderer)
{
    // 2 m cells: the terrain's features are tens of metres, and lavapipe pays per triangle.
    TerrainMeshOptions terrainOptions;
    terrainOptions.cellSize = 2.0f;
    TerrainMesh terrain = makeTerrainMesh(grown.scene, terrainOptions);
    GroundShade shade = makeGroundShade(grown, terrain);
    std::vector<engine::MeshVertex> vertices(terrain.positions.size());
    for (size_t i = 0; i < vertices.size(); ++i)
        vertices[i] = terrainVertex(terrain.positions[i], terrain.normals[i], shade.forest[i], shade.altitude[i]);
    renderer.setTerrain({vertices, terrain.indices});
}

std::vector<engine::TreeInstanceDesc> sceneInstances(const GrownScene& grown)
{
    std::vector<engine::TreeInstanceDesc> instances(grown.trees.size());
    for (size_t i = 0; i < grown.trees.size(); ++i) {
        const scene::ExpandedTree& t = grown.trees[i];
        engine::TreeInstanceDesc& d = instances[i];
        d.mesh = uint32_t(grown.resultOfTree[i]);
        d.position = glm::vec3(t.position);
        d.scale = t.scale;
        d.rotation = {0, std::sin(0.5f * t.rotation), 0, std::cos(0.5f * t.rotation)};
        if (const scene::Species* s = t.species.empty() ? nullptr : scene::findSpecies(grown.scene, t.species))
            d.barkColor = glm::vec3(float(s->bark.color[0]), float(s->bark.color[1]), float(s->bark.color[2]));
    }
    return instances;
}

engine::Lighting sceneLighting(const GrownScene& grown)
{
    engine::Lighting l = lightLighting(grown.scene);
    applyWindAndSky(grown.scene, l);
    return l;
}

engine::Lighting lightLighting(const scene::Scene& doc)
{
    engine::Lighting l;
    const scene::Vec3& d = doc.light.direction;
    l.sunDirection = glm::normalize(glm::vec3(float(d[0]), float(d[1]), float(d[2])));
    return l;
}

void applyWindAndSky(const scene::Scene& doc, engine::Lighting& l)
{
    l.wind = {};
    if (const std::optional<scene::Wind>& w = doc.wind) {
        const float a = float(w->direction * M_PI / 180);
        l.wind = {.strength = float(w->strength), .direction = {std::sin(a), std::cos(a)}, .gusts = float(w->gusts),
                  .gustSpeed = float(w->gustSpeed), .gustLength = float(w->gustLength)};
    }
    if (const std::optional<scene::Sky>& s = doc.sky)
        engine::applySkyModel(l, engine::sunDirectionAt(s->timeOfDay, s->latitude, s->dayOfYear), float(s->turbidity));
}

std::optional<engine::Camera> sceneCamera(const GrownScene& grown, const std::string& name)
{
    engine::Camera cam;
    const std::vector<scene::Camera>& cameras = grown.scene.cameras;
    const scene::Camera* chosen = nullptr;
    for (const scene::Camera& c : cameras)
        if (name.empty() || c.name == name) {
            chosen = &c;
            break;
        }
    if (!name.empty() && !chosen)
        return std::nullopt;
    if (chosen) {
        cam.position = glm::vec3(float(chosen->position[0]), float(chosen->position[1]), float(chosen->position[2]));
        glm::vec3 target(float(chosen->target[0]), float(chosen->target[1]), float(chosen->target[2]));
        cam.forward = glm::normalize(target - cam.position);
        cam.fovY = float(chosen->fovY) * 3.14159265f / 180.0f;
        return cam;
    }
    // No camera in the scene: look at the trees' bounds from the -z side, a little above.
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (size_t i = 0; i < grown.trees.size(); ++i) {
        const growth::TreeResult& r = grown.results[grown.resultOfTree[i]];
        glm::vec3 p(grown.trees[i].position);
        lo = glm::min(lo, p + r.boundsMin * grown.trees[i].scale);
        hi = glm::max(hi, p + r.boundsMax * grown.trees[i].scale);
    }
    if (lo.x > hi.x) {
        lo = glm::vec3(-5, 0, -5);
        hi = glm::vec3(5, 10, 5);
    }
    glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0.5f * glm::length(hi - lo);
    float distance = radius / std::tan(0.5f * cam.fovY) * 1.05f;
    cam.position = centre + glm::vec3(0, 0.15f * radius, -distance);
    cam.forward = glm::normalize(centre - cam.position);
    return cam;
}

} // namespace sylva
