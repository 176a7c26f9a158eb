// sylva export: grows a scene's trees (each distinct template once, as `sylva grow` does) and writes
// them as one glTF 2.0 file (gltf_export.h), atomically: the destination holds all of the new file or
// is left as it was.
#include "cli/cli_args.h"
#include "cli/command_table.h"
#include "export/gltf_export.h"
#include "cli/grow_report.h"
#include "cli/tile_option.h"
#include "grown/grown_scene.h"
#include "grown/terrain_mesh.h"

#include "growth/scene/atomic_file.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace sylva {

namespace {

const char* kExportUsage = R"(usage: sylva export SCENE -o OUT.glb|OUT.gltf [--tree ID] [--tile I/N | --tile X0,Z0,X1,Z1]
                    [--lod N] [--no-leaves] [--no-instancing] [--terrain] [--threads N] [--json]

Grows the trees of SCENE and writes them as glTF 2.0: binary (.glb) or text with the data embedded
(.gltf). Each distinct tree mesh is written once; trees sharing one (species variants) are placed with
EXT_mesh_gpu_instancing. Bark and leaf textures are embedded as PNG.
  -o, --output OUT  the file to write (replaced atomically; never left half-written)
  --tree ID         export only the tree with this id
  --tile I/N        export only the trees whose bases stand in tile I (0 to N-1) of the terrain cut
                    into N, and with --terrain only that part of the terrain (docs/tiles.md); a tile
                    without trees or terrain writes nothing and exits 0
  --tile X0,Z0,X1,Z1  the same for the rectangle [X0, X1) x [Z0, Z1), metres
  --lod N           level of detail; 0 (full detail) is the only level so far
  --no-leaves       bark only
  --no-instancing   one plain node per tree, for readers without EXT_mesh_gpu_instancing
  --terrain         add the scene's terrain as a mesh
  --threads N       worker threads for growing (default: all cores)
  --json            print one JSON object: {"file", "bytes", "meshes", "nodes", "trees", "templates",
                    "instancedGroups", "vertices", "triangles", "sceneTriangles", "seconds", "growSeconds"}
Exit codes: 0 written, 2 bad input (usage, scene, no trees, unwritable destination), 1 write failure.
)";

int usageError(const std::string& message)
{
    std::fprintf(stderr, "sylva export: %s\n\n%s", message.c_str(), kExportUsage);
    return 2;
}


std::string jsonString(const std::string& s)
{
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

} // namespace

int runExport(int argc, char** argv)
{
    // "-o" is the conventional short form; CliArgs only knows "--" options.
    std::vector<std::string> storage(argv, argv + argc);
    for (size_t i = 1; i < storage.size(); ++i)
        if (storage[i] == "-o")
            storage[i] = "--output";
    std::vector<char*> rewritten;
    for (std::string& s : storage)
        rewritten.push_back(s.data());

    CliArgs args(int(rewritten.size()), rewritten.data(), {"output", "tree", "tile", "lod", "threads"},
                 {"no-leaves", "no-instancing", "terrain", "json", "help"});
    if (args.flag("help")) {
        std::fputs(kExportUsage, stdout);
        return 0;
    }
    int64_t treeId = args.integer("tree", -1, 0, UINT32_MAX);
    int64_t lod = args.integer("lod", 0, 0, 1000);
    int threads = int(args.integer("threads", 0, 1, 1024));
    std::optional<scene::TileChoice> tile;
    std::string tileError;
    if (!args.ok())
        return usageError(args.error());
    if (!readTileOption(args, tile, tileError))
        return usageError(tileError);
    if (args.positional().size() != 1)
        return usageError("expected one SCENE");
    std::optional<std::string> output = args.value("output");
    if (!output || output->empty())
        return usageError("expected -o OUT.glb or -o OUT.gltf");
    if (lod != 0)
        return usageError("--lod " + std::to_string(lod) + ": only level 0 (full detail) exists so far");
    const std::filesystem::path outPath = *output;
    if (std::string problem = scene::destinationProblem(outPath); !problem.empty()) {
        std::fprintf(stderr, "sylva export: %s\n", problem.c_str());
        return 2;
    }
    const std::string extension = outPath.extension().string();
    GltfFormat format;
    if (extension == ".glb")
        format = GltfFormat::Binary;
    else if (extension == ".gltf")
        format = GltfFormat::Text;
    else
        return usageError("OUT must end in .glb or .gltf: " + *output);

    const std::string& path = args.positional()[0];
    auto t0 = std::chrono::steady_clock::now();
    GrownScene grown;
    std::vector<std::string> errors;
    if (!growScene(path, {.threads = threads, .onlyTree = treeId, .tile = tile, .progress = true, .onProgress = {}}, grown,
                   errors)) {
        for (const std::string& e : errors)
            std::fprintf(stderr, "%s\n", e.c_str());
        return 2;
    }
    // A tile's part of the terrain; none when the tile's rectangle misses it.
    TerrainMeshOptions terrainOptions;
    if (tile)
        terrainOptions.region = scene::clipToTerrain(scene::resolveTile(*tile, grown.scene.terrain), grown.scene.terrain);
    const bool withTerrain = args.flag("terrain") && !(terrainOptions.region && terrainOptions.region->empty());
    if (grown.trees.empty() && tile && !withTerrain) {
        // One job of a tiled bake: an empty tile is not an error (docs/tiles.md).
        std::fprintf(stderr, "sylva export: %s: tile %s holds no trees: nothing written\n", path.c_str(),
                     args.value("tile")->c_str());
        return 0;
    }
    if (grown.trees.empty() && !tile) {
        std::fprintf(stderr, "sylva export: %s: nothing to export: the scene has no trees\n", path.c_str());
        return 2;
    }

    TerrainMesh terrain;
    if (withTerrain)
        terrain = makeTerrainMesh(grown.scene, terrainOptions);
    ExportInput input = makeExportInput(grown, withTerrain ? &terrain : nullptr);
    ExportOptions options;
    options.format = format;
    options.leaves = !args.flag("no-leaves");
    options.instancing = !args.flag("no-instancing");
    options.generator = std::string("Sylva ") + SYLVA_VERSION;
    ProgressBar exportBar("exporting");
    options.progress = [&](size_t done, size_t total) { exportBar.update(done, total); };
    ExportResult result = buildGltf(input, options);
    exportBar.finish();
    if (!result.ok) {
        std::fprintf(stderr, "sylva export: %s: %s\n", path.c_str(), result.error.c_str());
        return 1;
    }
    scene::WriteResult written = writeExportFile(outPath, result.bytes);
    if (!written.ok) {
        std::fprintf(stderr, "sylva export: %s\n", written.error.c_str());
        return 1;
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const ExportStats& s = result.stats;
    if (args.flag("json")) {
        std::printf("{\"file\": %s, \"bytes\": %zu, \"format\": \"%s\", \"meshes\": %zu, \"nodes\": %zu, "
                    "\"trees\": %zu, \"templates\": %zu, \"instancedGroups\": %zu, \"vertices\": %zu, "
                    "\"triangles\": %zu, \"sceneTriangles\": %zu, \"seconds\": %.6f, \"growSeconds\": %.6f}\n",
                    jsonString(outPath.string()).c_str(), result.bytes.size(),
                    format == GltfFormat::Binary ? "glb" : "gltf", s.meshes, s.nodes, s.trees,
                    grown.results.size(), s.instancedGroups, s.vertices, s.triangles, s.sceneTriangles, seconds,
                    grown.growSeconds);
    } else {
        std::printf("%s: %zu bytes, %zu trees (%zu distinct, %zu instanced groups), %zu meshes, %zu nodes, "
                    "%zu vertices, %zu triangles (%zu drawn) in %.3f s\n",
                    outPath.string().c_str(), result.bytes.size(), s.trees, grown.results.size(),
                    s.instancedGroups, s.meshes, s.nodes, s.vertices, s.triangles, s.sceneTriangles, seconds);
    }
    return 0;
}

} // namespace sylva
