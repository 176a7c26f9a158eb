#include "command_json.h"

#include "json_reader.h"
#include "scene_json.h"
#include "tree_reader.h"

#include <set>

namespace scene {
namespace {

using detail::idx;
using detail::Json;
using detail::key;
using detail::Reader;
using Out = nlohmann::ordered_json;

constexpr int kScriptVersion = 1;
constexpr detail::Bounds kDelta = {-2 * detail::kLocalExtent, 2 * detail::kLocalExtent};

// Which ParamField bits the growth keys present in obj name.
uint32_t fieldsPresent(const Json& obj)
{
    uint32_t f = 0;
    auto top = [&](const char* k, ParamField bit) {
        if (obj.contains(k))
            f |= uint32_t(bit);
    };
    auto sub = [&](const char* k, std::initializer_list<std::pair<const char*, ParamField>> parts) {
        auto it = obj.find(k);
        if (it == obj.end() || !it->is_object())
            return;
        for (const auto& [name, bit] : parts)
            if (it->contains(name))
                f |= uint32_t(bit);
    };
    top("firstBuds", ParamField::FirstBuds);
    top("secondBuds", ParamField::SecondBuds);
    sub("branchAngle", {{"bottom", ParamField::BranchAngleBottom},
                        {"top", ParamField::BranchAngleTop},
                        {"jitter", ParamField::BranchAngleJitter}});
    top("phyllotaxis", ParamField::Phyllotaxis);
    top("azimuthJitter", ParamField::AzimuthJitter);
    top("crownStart", ParamField::CrownStart);
    top("gravitropism", ParamField::Gravitropism);
    top("phototropism", ParamField::Phototropism);
    top("lengthRatio", ParamField::LengthRatio);
    top("maxLevel", ParamField::MaxLevel);
    sub("forces", {{"slope", ParamField::ForceSlope},
                   {"tilt", ParamField::ForceTilt},
                   {"offset", ParamField::ForceOffset},
                   {"inclination", ParamField::ForceInclination},
                   {"a0", ParamField::ForceA0},
                   {"a1", ParamField::ForceA1}});
    sub("leaves", {{"perBranch", ParamField::LeavesPerBranch},
                   {"size", ParamField::LeavesSize},
                   {"color", ParamField::LeavesColor},
                   {"colorJitter", ParamField::LeavesColorJitter}});
    return f;
}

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
        if (op == "setVolume")
            return setVolume(j, ptr, step.command);
        if (op == "moveVolume")
            return moveVolume(j, ptr, step.command);
        if (op == "setVolumeParams")
            return setVolumeParams(j, ptr, step.command);
        if (op == "addVolume")
            return addVolume(j, ptr, step.command);
        if (op == "deleteVolume")
            return deleteVolume(j, ptr, step.command);
        if (op == "setTreeSeed")
            return setTreeSeed(j, ptr, step.command);
        if (op == "addTree")
            return addTree(j, ptr, step.command);
        if (op == "deleteTree")
            return deleteTree(j, ptr, step.command);
        r_.error(key(ptr, "op"), "unknown command \"" + op +
                                     "\" (expected setVolume, moveVolume, setVolumeParams, addVolume, deleteVolume, "
                                     "setTreeSeed, addTree, deleteTree, undo or redo)");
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

    bool setVolume(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "tree", "volume", "cb", "ct", "wb", "wt", "lines"});
        SetVolume c;
        bool ok = treeId(j, ptr, c.tree);
        ok = volumeIndex(j, ptr, c.volume) && ok;
        // The loader's volume reader, given only the shape keys.
        Json shape = Json::object();
        for (const char* k : {"cb", "ct", "wb", "wt", "lines"})
            if (j.contains(k))
                shape[k] = j[k];
        Volume v;
        ok = trees().readVolume(shape, ptr, v) && ok;
        c.shape = v.shape;
        out = c;
        return ok;
    }

    bool moveVolume(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "tree", "volume", "delta"});
        MoveVolume c;
        bool ok = treeId(j, ptr, c.tree);
        ok = volumeIndex(j, ptr, c.volume) && ok;
        ok = r_.field(j, ptr, "delta", true, [&](const Json& v, const std::string& p) { return r_.vec(v, p, kDelta, c.delta); }) &&
             ok;
        out = c;
        return ok;
    }

    bool setVolumeParams(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "tree", "volume", "params"});
        SetVolumeParams c;
        bool ok = treeId(j, ptr, c.tree);
        ok = volumeIndex(j, ptr, c.volume) && ok;
        ok = r_.field(j, ptr, "params", true, [&](const Json& v, const std::string& p) {
            if (!r_.object(v, p, detail::growthKeys()))
                return false;
            trees().readParams(v, p, c.params);
            c.fields = fieldsPresent(v);
            if (c.fields == 0) {
                r_.error(p, "names no growth parameter to set");
                return false;
            }
            return true;
        }) && ok;
        out = c;
        return ok;
    }

    bool addVolume(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "tree", "volume"});
        AddVolume c;
        bool ok = treeId(j, ptr, c.tree);
        ok = r_.field(j, ptr, "volume", true,
                      [&](const Json& v, const std::string& p) { return trees().readVolume(v, p, c.volume); }) &&
             ok;
        out = c;
        return ok;
    }

    bool deleteVolume(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "tree", "volume"});
        DeleteVolume c;
        bool ok = treeId(j, ptr, c.tree);
        ok = volumeIndex(j, ptr, c.volume) && ok;
        out = c;
        return ok;
    }

    bool setTreeSeed(const Json& j, const std::string& ptr, Command& out)
    {
        r_.object(j, ptr, {"op", "tree", "seed"});
        SetTreeSeed c;
        bool ok = treeId(j, ptr, c.tree);
        ok = r_.field(j, ptr, "seed", true, [&](const Json& v, const std::string& p) { return r_.u64(v, p, c.seed); }) && ok;
        out = c;
        return ok;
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
        r_.object(j, ptr, {"op", "tree"});
        DeleteTree c;
        bool ok = treeId(j, ptr, c.tree);
        out = c;
        return ok;
    }

    Reader r_;
    std::vector<LoadError>& errors_;
    const Scene& context_;
    std::set<std::string> species_;
};

Out intRange(const IntRange& r) { return r.min == r.max ? Out(r.min) : Out::array({r.min, r.max}); }

template <size_t N>
Out vec(const std::array<double, N>& v)
{
    Out a = Out::array();
    for (double x : v)
        a.push_back(x);
    return a;
}

Out paramsJson(const GrowthParams& g, uint32_t fields)
{
    auto has = [&](ParamField f) { return (fields & uint32_t(f)) != 0; };
    Out o = Out::object();
    if (has(ParamField::FirstBuds))
        o["firstBuds"] = intRange(g.firstBuds);
    if (has(ParamField::SecondBuds))
        o["secondBuds"] = intRange(g.secondBuds);
    Out angle = Out::object();
    if (has(ParamField::BranchAngleBottom))
        angle["bottom"] = g.branchAngle.bottom;
    if (has(ParamField::BranchAngleTop))
        angle["top"] = g.branchAngle.top;
    if (has(ParamField::BranchAngleJitter))
        angle["jitter"] = g.branchAngle.jitter;
    if (!angle.empty())
        o["branchAngle"] = angle;
    if (has(ParamField::Phyllotaxis))
        o["phyllotaxis"] = g.phyllotaxis;
    if (has(ParamField::AzimuthJitter))
        o["azimuthJitter"] = g.azimuthJitter;
    if (has(ParamField::CrownStart))
        o["crownStart"] = g.crownStart;
    if (has(ParamField::Gravitropism))
        o["gravitropism"] = g.gravitropism.min;
    if (has(ParamField::Phototropism))
        o["phototropism"] = g.phototropism.min;
    if (has(ParamField::LengthRatio))
        o["lengthRatio"] = g.lengthRatio;
    if (has(ParamField::MaxLevel))
        o["maxLevel"] = g.maxLevel;
    Out forces = Out::object();
    if (has(ParamField::ForceSlope))
        forces["slope"] = g.forces.slope;
    if (has(ParamField::ForceTilt))
        forces["tilt"] = g.forces.tilt;
    if (has(ParamField::ForceOffset))
        forces["offset"] = g.forces.offset;
    if (has(ParamField::ForceInclination))
        forces["inclination"] = g.forces.inclination;
    if (has(ParamField::ForceA0))
        forces["a0"] = g.forces.a0;
    if (has(ParamField::ForceA1))
        forces["a1"] = g.forces.a1;
    if (!forces.empty())
        o["forces"] = forces;
    Out leaves = Out::object();
    if (has(ParamField::LeavesPerBranch))
        leaves["perBranch"] = g.leaves.perBranch;
    if (has(ParamField::LeavesSize))
        leaves["size"] = g.leaves.size;
    if (has(ParamField::LeavesColor))
        leaves["color"] = vec(g.leaves.color);
    if (has(ParamField::LeavesColorJitter))
        leaves["colorJitter"] = g.leaves.colorJitter;
    if (!leaves.empty())
        o["leaves"] = leaves;
    return o;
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

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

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
                       o["delta"] = vec(c.delta);
                   },
                   [&](const SetVolumeParams& c) {
                       o["tree"] = c.tree;
                       o["volume"] = c.volume;
                       o["params"] = paramsJson(c.params, c.fields);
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
        result.errors.push_back({fileName, "", std::string("internal error while loading: ") + e.what()});
    }
    return result;
}

ScriptLoadResult loadScript(const std::filesystem::path& path, const Scene& context)
{
    std::string error;
    std::optional<std::string> text = detail::readFile(path.string(), error);
    if (!text) {
        ScriptLoadResult r;
        r.errors.push_back({path.string(), "", error});
        return r;
    }
    return parseScript(*text, path.string(), context);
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
