#include "command_json.h"

#include "growth_param_json.h"
#include "json_reader.h"
#include "load_failure.h"
#include "load_parts.h"
#include "overloaded.h"
#include "paint_json.h"
#include "scene_json.h"
#include "scene_load.h"
#include "sketch_json.h"
#include "terrain_json.h"
#include "species_commands.h"
#include "tree_reader.h"
#include "understory_json.h"
#include "weather_json.h"

#include <filesystem>
#include <new>
#include <set>
#include <span>
#include <stdexcept>

namespace scene {
namespace {

using detail::idx;
using detail::Json;
using detail::key;
using detail::Reader;
using Out = detail::OrderedJson;

constexpr int kScriptVersion = 1;
constexpr Bounds kDelta = {-2 * detail::kLocalExtent, 2 * detail::kLocalExtent};

class ScriptReader {
public:
    ScriptReader(const std::string& file, std::vector<LoadError>& errors, const Scene& context)
        : r_(file, errors), errors_(errors), context_(context)
    {
        for (const Species& s : context.species)
            species_.insert(s.name);
    }

    void read(const Json& root, Script& script)
    {
        if (!root.is_object()) {
            r_.error("", std::string("expected a JSON object at the top level, got ") + root.type_name());
            return;
        }
        bool header = r_.field(root, "", "format", true, [&](const Json& v, const std::string& p) {
            std::string f;
            if (!r_.string(v, p, f))
                return false;
            if (f != "sylva-script") {
                r_.error(p, "expected \"sylva-script\", got \"" + f + "\"");
                return false;
            }
            return true;
        });
        header = header && r_.field(root, "", "version", true, [&](const Json& v, const std::string& p) {
            int64_t version = 0;
            if (!r_.integer(v, p, INT64_MIN, INT64_MAX, version))
                return false;
            if (version != kScriptVersion) {
                r_.error(p, "unsupported version " + std::to_string(version) + " (this Sylva reads " +
                                std::to_string(kScriptVersion) + ")");
                return false;
            }
            return true;
        });
        if (!header)
            return;
        r_.object(root, "", {"format", "version", "commands"});
        r_.field(root, "", "commands", true, [&](const Json& v, const std::string& p) {
            if (!v.is_array()) {
                r_.wrongType(v, p, "an array of commands");
                return false;
            }
            for (size_t i = 0; i < v.size(); ++i) {
                ScriptStep step;
                step.pointer = idx(p, i);
                size_t before = errors_.size();
                if (readStep(v[i], step.pointer, step) && errors_.size() == before)
                    script.steps.push_back(std::move(step));
            }
            return true;
        });
    }

private:
    bool readStep(const Json& j, const std::string& ptr, ScriptStep& step)
    {
        if (!j.is_object()) {
            r_.wrongType(j, ptr, "a command object");
            return false;
        }
        std::string op;
        if (!r_.field(j, ptr, "op", true, [&](const Json& v, const std::string& p) { return r_.string(v, p, op); }))
            return false;
        if (op == "undo" || op == "redo") {
            r_.object(j, ptr, {"op"});
            step.kind = op == "undo" ? ScriptStep::Kind::Undo : ScriptStep::Kind::Redo;
            return true;
        }
        step.kind = ScriptStep::Kind::Apply;
        std::string expected;
        for (const CommandReader& c : commandReaders()) {
            if (op == c.op)
                return (this->*c.read)(j, ptr, step.command);
            expected += std::string(c.op) + ", ";
        }
        r_.error(key(ptr, "op"), "unknown command \"" + op + "\" (expected " + expected + "undo or redo)");
        return false;
    }

    detail::TreeReader trees() { return detail::TreeReader(r_, context_.branchBudget, context_.terrain, species_); }

    bool treeId(const Json& j, const std::string& ptr, uint32_t& id)
    {
        return r_.field(j, ptr, "tree", true, [&](const Json& v, const std::string& p) { return r_.u32(v, p, id); });
    }

    bool volumeIndex(const Json& j, const std::string& ptr, int& volume)
    {
        return r_.field(j, ptr, "volume", true,
                        [&](const Json& v, const std::string& p) { return r_.integer(v, p, 0, 63, volume); });
    }

    // Checks the command's keys, reads its tree id and then the rest (rest(c)), and gives it to out.
    template <class C, class Rest>
    bool command(const Json& j, const std::string& ptr, std::initializer_list<std::string_view> keys, Command& out,
                 Rest&& rest)
    {
        r_.object(j, ptr, keys);
        C c;
        bool ok = treeId(j, ptr, c.tree);
        ok = rest(c) && ok;
        out = c;
        return ok;
    }

    bool setVolume(const Json& j, const std::string& ptr, Command& out)
    {
        return command<SetVolume>(j, ptr, {"op", "tree", "volume", "cb", "ct", "wb", "wt", "lines"}, out, [&](SetVolume& c) {
            bool ok = volumeIndex(j, ptr, c.volume);
            // The loader's volume reader, given only the shape keys.
            Json shape = Json::object();
            for (const char* k : {"cb", "ct", "wb", "wt", "lines"})
                if (j.contains(k))
                    shape[k] = j[k];
            Volume v;
            ok = trees().readVolume(shape, ptr, v) && ok;
            c.shape = v.shape;
            return ok;
        });
    }

    bool moveVolume(const Json& j, const std::string& ptr, Command& out)
    {
        return command<MoveVolume>(j, ptr, {"op", "tree", "volume", "delta"}, out, [&](MoveVolume& c) {
            bool ok = volumeIndex(j, ptr, c.volume);
            return r_.field(j, ptr, "delta", true,
                            [&](const Json& v, const std::string& p) { return r_.vec(v, p, kDelta, c.delta); }) &&
                   ok;
        });
    }

    bool setVolumeParams(const Json& j, const std::string& ptr, Command& out)
    {
        return command<SetVolumeParams>(j, ptr, {"op", "tree", "volume", "params"}, out, [&](SetVolumeParams& c) {
            bool ok = volumeIndex(j, ptr, c.volume);
            return r_.field(j, ptr, "params", true, [&](const Json& v, const std::string& p) { return readParams(v, p, c); }) &&
                   ok;
        });
    }

    bool readParams(const Json& v, const std::string& p, SetVolumeParams& c)
    {
        if (!r_.object(v, p, {}, growthKeys()))
            return false;
        trees().readParams(v, p, c.params);
        c.fields = detail::paramsPresent(v);
        if (c.fields == 0) {
            r_.error(p, "names no growth parameter to set");
            return false;
        }
        return true;
    }

    bool addVolume(const Json& j, const std::string& ptr, Command& out)
    {
        return command<AddVolume>(j, ptr, {"op", "tree", "volume"}, out, [&](AddVolume& c) {
            return r_.field(j, ptr, "volume", true,
                            [&](const Json& v, const std::string& p) { return trees().readVolume(v, p, c.volume); });
        });
    }

    bool deleteVolume(const Json& j, const std::string& ptr, Command& out)
    {
        return command<DeleteVolume>(j, ptr, {"op", "tree", "volume"}, out,
                                     [&](DeleteVolume& c) { return volumeIndex(j, ptr, c.volume); });
    }

    bool setTreeSeed(const Json& j, const std::string& ptr, Command& out)
    {
        return command<SetTreeSeed>(j, ptr, {"op", "tree", "seed"}, out, [&](SetTreeSeed& c) {
            return r_.field(j, ptr, "seed", true, [&](const Json& v, const std::string& p) { return r_.u64(v, p, c.seed); });
        });
    }

    bool addTree(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "tree"});
        AddTree c;
        bool ok = r_.field(j, ptr, "tree", true, [&](const Json& v, const std::string& p) {
            bool idOk = false;
            return trees().readTree(v, p, c.tree, idOk) && idOk;
        });
        out = c;
        return ok;
    }

    bool deleteTree(const Json& j, const std::string& ptr, Command& out)
    {
        return command<DeleteTree>(j, ptr, {"op", "tree"}, out, [](DeleteTree&) { return true; });
    }

    // The species commands (species_commands.h). Names they add join those later trees may refer to.
    bool speciesName(const Json& j, const std::string& ptr, const char* k, std::string& out)
    {
        return r_.field(j, ptr, k, true, [&](const Json& v, const std::string& p) {
            if (!r_.string(v, p, out))
                return false;
            if (!detail::validSpeciesName(out)) {
                r_.error(p, "species names are 1-64 characters of A-Z a-z 0-9 _ -, got \"" + out + "\"");
                return false;
            }
            return true;
        });
    }

    bool brushStroke(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "stroke"});
        BrushStroke c;
        bool ok = r_.field(j, ptr, "stroke", true, [&](const Json& v, const std::string& p) {
            return detail::readStroke(r_, v, p, {context_.terrain, species_}, c.stroke);
        });
        out = c;
        return ok;
    }

    bool placeTree(const Json& j, const std::string& ptr, Command& out)
    {
        return command<PlaceTree>(j, ptr, {"op", "tree", "position", "rotation", "scale"}, out, [&](PlaceTree& c) {
            r_.optional(j, ptr, "position", c.position, [&](const Json& v, const std::string& p, Vec2& x) { return r_.vec(v, p, detail::kWorld, x); });
            r_.optNumber(j, ptr, "rotation", {-360, 360}, c.rotation);
            r_.optNumber(j, ptr, "scale", {0, 100, true}, c.scale);
            if (!c.position && !c.rotation && !c.scale) {
                r_.error(ptr, "give a position, rotation or scale");
                return false;
            }
            return true;
        });
    }

    bool speciesBody(const Json& j, const std::string& ptr, Species& s)
    {
        return r_.field(j, ptr, "species", true, [&](const Json& v, const std::string& p) {
            return detail::readSpeciesBody(r_, v, p, context_.branchBudget, s);
        });
    }

    bool addSpecies(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "species", "preset"});
        AddSpecies c;
        bool ok = false;
        if (j.contains("species") == j.contains("preset"))
            r_.error(ptr, "give either \"species\" (a species object) or \"preset\" (a species preset file)");
        else if (j.contains("species"))
            ok = speciesBody(j, ptr, c.species);
        else
            ok = readPreset(j["preset"], key(ptr, "preset"), c.species);
        species_.insert(c.species.name);
        out = c;
        return ok;
    }

    // A preset path, read relative to the script's folder (as a scene's are to the scene's) and kept as
    // written: what the scene saves.
    bool readPreset(const Json& v, const std::string& p, Species& s)
    {
        std::string preset;
        if (!r_.string(v, p, preset))
            return false;
        if (preset.empty()) {
            r_.error(p, "must not be empty");
            return false;
        }
        const std::filesystem::path path = (std::filesystem::path(r_.file()).parent_path() / preset).lexically_normal();
        InputRead read = readInput(path, InputKind::Preset);
        if (!read.bytes) {
            r_.error(p, "preset " + path.string() + ": " + read.error);
            return false;
        }
        SpeciesLoadResult loaded = parseSpeciesFile(*read.bytes, path.string());
        addErrors(errors_, loaded.errors);
        if (!loaded.species)
            return false;
        s = std::move(*loaded.species);
        s.preset = preset;
        return true;
    }

    bool setSpecies(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "species"});
        SetSpecies c;
        bool ok = speciesBody(j, ptr, c.species);
        out = c;
        return ok;
    }

    bool renameSpecies(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "name", "to"});
        RenameSpecies c;
        bool ok = speciesName(j, ptr, "name", c.name);
        ok = speciesName(j, ptr, "to", c.to) && ok;
        species_.insert(c.to);
        out = c;
        return ok;
    }

    bool deleteSpecies(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "name"});
        DeleteSpecies c;
        bool ok = speciesName(j, ptr, "name", c.name);
        out = c;
        return ok;
    }

    bool deriveSpecies(const Json& j, const std::string& ptr, Command& out)
    {
        return command<DeriveSpecies>(j, ptr, {"op", "tree", "name", "spread"}, out, [&](DeriveSpecies& c) {
            bool ok = speciesName(j, ptr, "name", c.name);
            ok = r_.optNumber(j, ptr, "spread", {0, kMaxDeriveSpread}, c.spread) && ok;
            species_.insert(c.name);
            return ok;
        });
    }

    // The sketch commands: one reader, the op deciding which keys it takes.
    bool sketchCommand(const Json& j, const std::string& ptr, SketchOp op, std::initializer_list<std::string_view> keys,
                       Command& out)
    {
        return command<SketchEdit>(j, ptr, keys, out, [&](SketchEdit& c) {
            c.op = op;
            bool ok = true;
            auto stroke = [&](const char* name, bool required, size_t least, std::vector<glm::dvec2>& into) {
                ok = r_.field(j, ptr, name, required, [&](const Json& v, const std::string& p) {
                    return detail::readStroke(r_, v, p, least, into);
                }) && ok;
            };
            bool needCamera = op == SketchOp::Branch || op == SketchOp::Stroke || op == SketchOp::Twig ||
                              op == SketchOp::Envelope || (op == SketchOp::Pick && j.contains("lasso"));
            ok = r_.field(j, ptr, "camera", needCamera, [&](const Json& v, const std::string& p) {
                sketch::SketchCamera cam;
                if (!detail::readSketchCamera(r_, v, p, cam))
                    return false;
                c.camera = cam;
                return true;
            }) && ok;
            if (op == SketchOp::Branch) {
                stroke("left", true, 2, c.left);
                stroke("right", true, 2, c.right);
            }
            if (op == SketchOp::Stroke || op == SketchOp::Twig)
                stroke("points", true, 2, c.points);
            if (op == SketchOp::Envelope || op == SketchOp::LeafShape)
                stroke("points", true, 3, c.points);
            if (op == SketchOp::Predict || op == SketchOp::Propagate)
                ok = r_.field(j, ptr, "branch", true, [&](const Json& v, const std::string& p) { return r_.u32(v, p, c.branch); }) && ok;
            if (op == SketchOp::Pick)
                ok = readPick(j, ptr, c) && ok;
            if (op == SketchOp::Leaves)
                ok = detail::readLeafFields(r_, j, ptr, true, c.leaves) && ok;
            if (op == SketchOp::Spread)
                ok = r_.field(j, ptr, "rule", false, [&](const Json& v, const std::string& p) {
                    sketch::SpreadRule rule{};
                    if (!detail::readSpreadRule(r_, v, p, rule))
                        return false;
                    c.rule = rule;
                    return true;
                }) && ok;
            return ok;
        });
    }

    bool readPick(const Json& j, const std::string& ptr, SketchEdit& c)
    {
        if (j.contains("lasso") == j.contains("branches")) {
            r_.error(ptr, "give either \"branches\" (ids) or \"lasso\" (a polygon with a camera)");
            return false;
        }
        if (j.contains("lasso"))
            return detail::readStroke(r_, j["lasso"], key(ptr, "lasso"), 3, c.points);
        const Json& ids = j["branches"];
        const std::string p = key(ptr, "branches");
        if (!r_.array(ids, p, "a pick", 100000, "branch ids"))
            return false;
        bool ok = true;
        c.branches.resize(ids.size());
        for (size_t i = 0; i < ids.size(); ++i)
            ok = r_.u32(ids[i], idx(p, i), c.branches[i]) && ok;
        return ok;
    }

    bool sketchBranch(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Branch, {"op", "tree", "camera", "left", "right"}, o); }
    bool stroke(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Stroke, {"op", "tree", "camera", "points"}, o); }
    bool spread(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Spread, {"op", "tree", "camera", "rule"}, o); }
    bool predict(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Predict, {"op", "tree", "branch"}, o); }
    bool pick(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Pick, {"op", "tree", "branches", "lasso", "camera"}, o); }
    bool propagate(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Propagate, {"op", "tree", "branch"}, o); }
    bool sketchTwig(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Twig, {"op", "tree", "camera", "points"}, o); }
    bool envelope(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Envelope, {"op", "tree", "camera", "points"}, o); }
    bool sketchLeaves(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::Leaves, {"op", "tree", "color", "size", "perBranch"}, o); }
    bool sketchLeafShape(const Json& j, const std::string& p, Command& o) { return sketchCommand(j, p, SketchOp::LeafShape, {"op", "tree", "points"}, o); }

    // The terrain commands: no tree; the keys of the terrain object (scenes/README.md, "Terrain").
    bool setTerrain(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "size", "height", "featureSize", "resolution", "seed"});
        SetTerrain c;
        bool ok = r_.field(j, ptr, "size", false, [&](const Json& v, const std::string& p) {
            Vec2 size{};
            if (!r_.vec(v, p, detail::kTerrainSize, size))
                return false;
            c.size = size;
            return true;
        });
        ok = r_.optNumber(j, ptr, "height", detail::kTerrainHeight, c.height) && ok;
        ok = r_.optNumber(j, ptr, "featureSize", detail::kFeatureSize, c.featureSize) && ok;
        ok = r_.optNumber(j, ptr, "resolution", detail::kResolution, c.resolution) && ok;
        ok = r_.optU64(j, ptr, "seed", c.seed) && ok;
        if (ok && !c.size && !c.height && !c.featureSize && !c.resolution && !c.seed) {
            r_.error(ptr, "names no terrain field to set (size, height, featureSize, resolution or seed)");
            ok = false;
        }
        out = c;
        return ok;
    }

    // The scene's season (scenes/README.md, "Looks and seasons"): no "season" unsets it (summer).
    bool setSeason(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "season"});
        SetSeason c;
        bool ok = r_.optNumber(j, ptr, "season", {kSeasonMin, kSeasonMax}, c.season);
        out = c;
        return ok;
    }

    bool terrainStroke(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "edit"});
        TerrainStroke c;
        bool ok = r_.field(j, ptr, "edit", true,
                           [&](const Json& v, const std::string& p) { return detail::readTerrainEdit(r_, v, p, c.edit); });
        out = c;
        return ok;
    }

    // The understory commands: no tree; layer and stroke objects as in the document ("Understory").
    bool setUnderstoryLayer(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "layer"});
        SetUnderstoryLayer c;
        bool ok = r_.field(j, ptr, "layer", true, [&](const Json& v, const std::string& p) {
            return detail::readUnderstoryLayer(r_, v, p, {}, c.layer);
        });
        out = c;
        return ok;
    }

    bool deleteUnderstoryLayer(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "name"});
        DeleteUnderstoryLayer c;
        bool ok = r_.field(j, ptr, "name", true,
                           [&](const Json& v, const std::string& p) { return detail::readLayerName(r_, v, p, c.name); });
        out = c;
        return ok;
    }

    bool understoryStroke(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "layer", "stroke"});
        UnderstoryStroke c;
        bool ok = r_.field(j, ptr, "layer", true,
                           [&](const Json& v, const std::string& p) { return detail::readLayerName(r_, v, p, c.layer); });
        ok = r_.field(j, ptr, "stroke", true,
                      [&](const Json& v, const std::string& p) { return detail::readCoverStroke(r_, v, p, c.stroke); }) &&
             ok;
        out = c;
        return ok;
    }

    // The wind and sky commands: the whole object as the scene holds it, or null for none.
    template <class T, class ReadFn>
    bool weatherCommand(const Json& j, const std::string& ptr, const char* name, ReadFn readValue, std::optional<T>& out)
    {
        r_.object(j, ptr, {"op", name});
        return r_.field(j, ptr, name, true, [&](const Json& v, const std::string& p) {
            if (v.is_null()) {
                out.reset();
                return true;
            }
            T value;
            if (!readValue(r_, v, p, value))
                return false;
            out = value;
            return true;
        });
    }

    bool setWind(const Json& j, const std::string& ptr, Command& out)
    {
        SetWind c;
        bool ok = weatherCommand(j, ptr, "wind", detail::readWind, c.wind);
        out = c;
        return ok;
    }

    bool setSky(const Json& j, const std::string& ptr, Command& out)
    {
        SetSky c;
        bool ok = weatherCommand(j, ptr, "sky", detail::readSky, c.sky);
        out = c;
        return ok;
    }

    struct CommandReader {
        const char* op;
        bool (ScriptReader::*read)(const Json&, const std::string&, Command&);
    };
    static std::span<const CommandReader> commandReaders();

    Reader r_;
    std::vector<LoadError>& errors_;
    const Scene& context_;
    std::set<std::string> species_;
};

// Every command a script may give (besides undo and redo), in the order the error message lists them.
std::span<const ScriptReader::CommandReader> ScriptReader::commandReaders()
{
    static const CommandReader readers[] = {
        {"setVolume", &ScriptReader::setVolume},       {"moveVolume", &ScriptReader::moveVolume},
        {"setVolumeParams", &ScriptReader::setVolumeParams}, {"addVolume", &ScriptReader::addVolume},
        {"deleteVolume", &ScriptReader::deleteVolume}, {"setTreeSeed", &ScriptReader::setTreeSeed},
        {"addTree", &ScriptReader::addTree},           {"deleteTree", &ScriptReader::deleteTree},
        {"sketchBranch", &ScriptReader::sketchBranch}, {"stroke", &ScriptReader::stroke},
        {"spread", &ScriptReader::spread},             {"predict", &ScriptReader::predict},
        {"pick", &ScriptReader::pick},                 {"propagate", &ScriptReader::propagate},
        {"sketchLeaves", &ScriptReader::sketchLeaves}, {"sketchTwig", &ScriptReader::sketchTwig},
        {"envelope", &ScriptReader::envelope},         {"sketchLeafShape", &ScriptReader::sketchLeafShape},
        {"setTerrain", &ScriptReader::setTerrain},     {"terrainStroke", &ScriptReader::terrainStroke},
        {"addSpecies", &ScriptReader::addSpecies},     {"setSpecies", &ScriptReader::setSpecies},
        {"renameSpecies", &ScriptReader::renameSpecies}, {"deleteSpecies", &ScriptReader::deleteSpecies},
        {"deriveSpecies", &ScriptReader::deriveSpecies},
        {"brushStroke", &ScriptReader::brushStroke},   {"placeTree", &ScriptReader::placeTree},
        {"setUnderstoryLayer", &ScriptReader::setUnderstoryLayer},
        {"deleteUnderstoryLayer", &ScriptReader::deleteUnderstoryLayer},
        {"understoryStroke", &ScriptReader::understoryStroke},
        {"setSeason", &ScriptReader::setSeason},
        {"setWind", &ScriptReader::setWind},           {"setSky", &ScriptReader::setSky},
    };
    return readers;
}

void shapeInto(Out& o, const std::variant<Frustum, Lines>& shape)
{
    Volume v;
    v.shape = shape;
    Out full = Out(detail::volumeJson(v));
    for (const char* k : {"cb", "ct", "wb", "wt", "lines"})
        if (full.contains(k))
            o[k] = full[k];
}

void sketchInto(Out& o, const SketchEdit& c)
{
    o["tree"] = c.tree;
    if (c.camera)
        o["camera"] = detail::sketchCameraJson(*c.camera);
    switch (c.op) {
    case SketchOp::Branch:
        o["left"] = detail::strokeJson(c.left);
        o["right"] = detail::strokeJson(c.right);
        break;
    case SketchOp::Stroke:
    case SketchOp::Twig:
    case SketchOp::Envelope:
    case SketchOp::LeafShape:
        o["points"] = detail::strokeJson(c.points);
        break;
    case SketchOp::Predict:
    case SketchOp::Propagate:
        o["branch"] = c.branch;
        break;
    case SketchOp::Pick:
        if (c.points.empty())
            o["branches"] = c.branches;
        else
            o["lasso"] = detail::strokeJson(c.points);
        break;
    case SketchOp::Leaves:
        o["color"] = Out::array({c.leaves.color.x, c.leaves.color.y, c.leaves.color.z});
        o["size"] = c.leaves.size;
        o["perBranch"] = c.leaves.perBranch;
        break;
    case SketchOp::Spread:
        if (c.rule)
            o["rule"] = *c.rule == sketch::SpreadRule::Thesis ? "thesis" : "bounded";
        break;
    }
}

void setTerrainInto(Out& o, const SetTerrain& c)
{
    if (c.size)
        o["size"] = detail::vecJson(*c.size);
    if (c.height)
        o["height"] = *c.height;
    if (c.featureSize)
        o["featureSize"] = *c.featureSize;
    if (c.resolution)
        o["resolution"] = *c.resolution;
    if (c.seed)
        o["seed"] = *c.seed;
}

Out commandJson(const Command& command)
{
    Out o = Out::object();
    o["op"] = commandName(command);
    std::visit(Overloaded{
                   [&](const SetVolume& c) {
                       o["tree"] = c.tree;
                       o["volume"] = c.volume;
                       shapeInto(o, c.shape);
                   },
                   [&](const MoveVolume& c) {
                       o["tree"] = c.tree;
                       o["volume"] = c.volume;
                       o["delta"] = detail::vecJson(c.delta);
                   },
                   [&](const SetVolumeParams& c) {
                       o["tree"] = c.tree;
                       o["volume"] = c.volume;
                       o["params"] = Out::object();
                       detail::writeGrowthParams(o["params"], c.params, c.fields, false);
                   },
                   [&](const AddVolume& c) {
                       o["tree"] = c.tree;
                       o["volume"] = Out(detail::volumeJson(c.volume));
                   },
                   [&](const DeleteVolume& c) {
                       o["tree"] = c.tree;
                       o["volume"] = c.volume;
                   },
                   [&](const SetTreeSeed& c) {
                       o["tree"] = c.tree;
                       o["seed"] = c.seed;
                   },
                   [&](const AddTree& c) { o["tree"] = Out(detail::treeJson(c.tree)); },
                   [&](const DeleteTree& c) { o["tree"] = c.tree; },
                   [&](const SketchEdit& c) { sketchInto(o, c); },
                   [&](const SetTerrain& c) { setTerrainInto(o, c); },
                   [&](const SetSeason& c) {
                       if (c.season)
                           o["season"] = *c.season;
                   },
                   [&](const TerrainStroke& c) { o["edit"] = detail::terrainEditJson(c.edit); },
                   [&](const AddSpecies& c) {
                       if (c.species.preset)
                           o["preset"] = *c.species.preset;
                       else
                           o["species"] = Out(detail::speciesJson(c.species));
                   },
                   [&](const SetSpecies& c) { o["species"] = Out(detail::speciesJson(c.species)); },
                   [&](const RenameSpecies& c) {
                       o["name"] = c.name;
                       o["to"] = c.to;
                   },
                   [&](const DeleteSpecies& c) { o["name"] = c.name; },
                   [&](const DeriveSpecies& c) {
                       o["tree"] = c.tree;
                       o["name"] = c.name;
                       o["spread"] = c.spread;
                   },
                   [&](const BrushStroke& c) { o["stroke"] = detail::strokeJson(c.stroke); },
                   [&](const PlaceTree& c) {
                       o["tree"] = c.tree;
                       if (c.position)
                           o["position"] = detail::vecJson(*c.position);
                       if (c.rotation)
                           o["rotation"] = *c.rotation;
                       if (c.scale)
                           o["scale"] = *c.scale;
                   },
                   [&](const SetUnderstoryLayer& c) { o["layer"] = detail::understoryLayerJson(c.layer); },
                   [&](const DeleteUnderstoryLayer& c) { o["name"] = c.name; },
                   [&](const UnderstoryStroke& c) {
                       o["layer"] = c.layer;
                       o["stroke"] = detail::coverStrokeJson(c.stroke);
                   },
                   [&](const SetWind& c) { o["wind"] = c.wind ? detail::windJson(*c.wind) : Out(nullptr); },
                   [&](const SetSky& c) { o["sky"] = c.sky ? detail::skyJson(*c.sky) : Out(nullptr); },
               },
               command);
    return o;
}

} // namespace

ScriptLoadResult parseScript(std::string_view text, const std::string& fileName, const Scene& context)
{
    ScriptLoadResult result;
    try {
        detail::StrictParse parsed = detail::parseStrict(text, fileName);
        result.errors = std::move(parsed.errors);
        if (!parsed.root)
            return result;
        Script script;
        ScriptReader(fileName, result.errors, context).read(*parsed.root, script);
        if (result.errors.empty())
            result.script = std::move(script);
    } catch (const std::exception& e) {
        result.script.reset();
        detail::addLoadFailure(result.errors, fileName, e);
    }
    return result;
}

ScriptLoadResult loadScript(const std::filesystem::path& path, const Scene& context)
{
    return detail::parseFile<ScriptLoadResult>(
        path, InputKind::Script, [&](std::string_view text, const std::string& fileName) { return parseScript(text, fileName, context); });
}

std::string serializeScript(const Script& script)
{
    Out o = Out::object();
    o["format"] = "sylva-script";
    o["version"] = kScriptVersion;
    Out commands = Out::array();
    for (const ScriptStep& s : script.steps) {
        if (s.kind == ScriptStep::Kind::Apply)
            commands.push_back(commandJson(s.command));
        else
            commands.push_back(Out{{"op", s.kind == ScriptStep::Kind::Undo ? "undo" : "redo"}});
    }
    o["commands"] = std::move(commands);
    return o.dump(2, ' ', false, Out::error_handler_t::replace) + "\n";
}

} // namespace scene
