// The ground as the scene stands on it: the terrain's noise (terrain.h) as its edits changed it.
//
// Without edits the field is the noise itself, bit for bit. With edits, what they did is held on a grid
// of nodes cellSize() apart, aligned on the world origin (node (i, j) at x = i * cell, z = j * cell) and
// covering the terrain rectangle: at each node the share of the noise kept (1 where no edit reached)
// and the metres added (stored only over the rectangle the strokes reach). Between nodes the height is the noise there times the bilinear share plus the
// bilinear metres. So ground no stroke reaches keeps exactly its noise height (and the trees on it their
// positions), a fully flattened or smoothed patch loses the noise's detail finer than a cell too, and
// resizing the terrain leaves the nodes where they were.
//
// cell = max(resolution, max(size x, size z) / 2040): at most 2043 x 2043 nodes (33 MB stored at most),
// whatever the terrain's size. Beyond the rectangle the nearest edge node holds.
//
// Edits apply in order, each to the ground the earlier ones left. At distance d from the stroke's path
// (a polyline; one point is a disc) a node has the weight w = 1 within radius * (1 - falloff), falling
// by a smoothstep to 0 at the radius:
//   raise, lower: the node's height changes by +- strength * w;
//   smooth: it moves toward the mean ground height of the (2h + 1)^2 nodes around it, h = radius /
//           (2 cell) rounded, in [1, 64] (a box filter along x then z, of the ground before this
//           edit), by the fraction a = strength * w;
//   flatten: it moves toward the height at the path's first point (before this edit) by a.
// The work is sequential over nodes in a fixed order: the same Terrain and seed give the same field
// bit for bit. Building costs about the area the strokes cover (plus one allocation of the grid); then
// height() is one noise evaluation and two bilinear reads. Immutable once built, so thread-safe.
#pragma once

#include "scene.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace scene {

class TerrainField {
public:
    TerrainField(const Terrain& terrain, uint64_t seed);

    // Height in metres at world (x, z) metres.
    float height(float x, float z) const;

    bool edited() const { return !change_.empty(); } // some stroke reaches the terrain
    double cellSize() const { return cell_; }
    // The nodes stored: the bounding rectangle of the nodes the strokes reach (0 x 0 without edits).
    int nodesX() const { return stored_.empty() ? 0 : int(stored_.width()); }
    int nodesZ() const { return stored_.empty() ? 0 : int(stored_.depth()); }

private:
    // Node indices [i0, i1] x [j0, j1], inclusive; empty when i1 < i0 or j1 < j0.
    struct Box {
        int64_t i0 = 0, i1 = -1, j0 = 0, j1 = -1;
        bool empty() const { return i1 < i0 || j1 < j0; }
        int64_t width() const { return i1 - i0 + 1; }
        int64_t depth() const { return j1 - j0 + 1; }
        size_t size() const { return empty() ? 0 : size_t(width() * depth()); }
        bool contains(int64_t i, int64_t j) const { return i >= i0 && i <= i1 && j >= j0 && j <= j1; }
        size_t slot(int64_t i, int64_t j) const { return size_t((j - j0) * width() + (i - i0)); }
        Box unite(const Box& o) const;
    };
    struct Node {
        double keep, change;
    };

    Node at(int64_t i, int64_t j) const; // node (i, j) clamped to the grid; (1, 0) where no stroke reached
    double noiseAt(int64_t i, int64_t j) const;
    double groundAt(int64_t i, int64_t j) const;
    Box footprint(const TerrainEdit& edit) const; // the grid's nodes within the edit's reach (a box)
    void apply(const TerrainEdit& edit);
    std::vector<double> weights(const TerrainEdit& edit, const Box& box) const;
    std::vector<double> means(const Box& box, int half) const;

    Terrain terrain_; // the noise parameters (edits cleared)
    uint64_t seed_ = 0;
    double cell_ = 1;
    Box grid_;   // every node of the terrain rectangle
    Box stored_; // the nodes held below
    // Per stored node, row-major; empty without edits. The ground at a node is keep * noise + change.
    std::vector<float> keep_;   // the share of the noise kept, [0, 1]
    std::vector<float> change_; // metres
};

// The field of `terrain` with noise seed `seed`, shared: a small cache keyed by the terrain's content
// (the last few asked for) builds each one once. Thread-safe.
std::shared_ptr<const TerrainField> terrainField(const Terrain& terrain, uint64_t seed);

// The same with the scene's terrain and terrainSeed(scene).
std::shared_ptr<const TerrainField> terrainField(const Scene& scene);

} // namespace scene
