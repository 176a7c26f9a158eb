#include "scene_save.h"

#include "growth_param_json.h"
#include "json_write.h"
#include "paint_json.h"
#include "preset_path.h"
#include "scene_json.h"
#include "sketch_json.h"
#include "terrain_json.h"
#include "understory_json.h"
#include "weather_json.h"

#include <nlohmann/json.hpp>

namespace scene {
namespace {

using Json = detail::OrderedJson;

using detail::minMaxJson;
using detail::vecJson;

// Only what differs from the defaults, so files stay short and a changed default reaches them.
void writeGrowth(Json& o, const GrowthParams& g, bool tropismRanges)
{
    detail::writeGrowthParams(o, g, detail::paramsDiffering(g, GrowthParams{}), tropismRanges);
}

Json speciesBody(const Species& s)
{
    Json o = Json::object();
    o["name"] = s.name;
    if (s.seedName)
        o["seedName"] = *s.seedName;
    if (s.variants != 0)
        o["variants"] = s.variants;
    if (s.stackCount != IntRange{1, 1})
        o["stackCount"] = minMaxJson(s.stackCount);
    Json vs = Json::array();
    for (const VolumeTemplate& t : s.volumes) {
        Json v = Json::object();
        v["height"] = minMaxJson(t.height);
        v["bottomWidth"] = minMaxJson(t.bottomWidth);
        v["topWidth"] = minMaxJson(t.topWidth);
        if (t.tilt != Range{0, 0})
            v["tilt"] = minMaxJson(t.tilt);
        writeGrowth(v, t.params, true);
        vs.push_back(std::move(v));
    }
    o["volumes"] = std::move(vs);
    if (s.bark != Bark{})
        o["bark"] = Json{{"color", vecJson(s.bark.color)}};
    if (s.placement)
        o["placement"] = detail::placementJson(*s.placement);
    if (s.age)
        o["age"] = minMaxJson(*s.age);
    if (s.look)
        o["look"] = std::string(speciesLookName(*s.look));
    return o;
}

Json volume(const Volume& v)
{
    Json o = Json::object();
    if (v.name)
        o["name"] = *v.name;
    if (v.kind == VolumeKind::Independent)
        o["kind"] = "independent";
    if (v.parent >= 0)
        o["parent"] = v.parent;
    if (const auto* f = std::get_if<Frustum>(&v.shape)) {
        o["cb"] = vecJson(f->cb);
        o["ct"] = vecJson(f->ct);
        o["wb"] = f->wb;
        o["wt"] = f->wt;
    } else {
        const Lines& l = std::get<Lines>(v.shape);
        o["lines"] = Json{{"bottom", Json::array({vecJson(l.bottom[0]), vecJson(l.bottom[1])})},
                          {"top", Json::array({vecJson(l.top[0]), vecJson(l.top[1])})},
                          {"planeNormal", vecJson(l.planeNormal)}};
    }
    if (v.attach)
        o["attach"] = vecJson(*v.attach);
    writeGrowth(o, v.params, false);
    return o;
}

Json tree(const Tree& t, bool sketchBody = true)
{
    Json j = Json::object();
    j["id"] = t.id;
    j["position"] = vecJson(t.position);
    if (t.seed)
        j["seed"] = *t.seed;
    if (t.rotation)
        j["rotation"] = *t.rotation;
    if (t.scale)
        j["scale"] = *t.scale;
    if (t.species)
        j["species"] = *t.species;
    if (!t.volumes.empty()) {
        Json vs = Json::array();
        for (const Volume& v : t.volumes)
            vs.push_back(volume(v));
        j["volumes"] = std::move(vs);
    }
    if (t.sketch)
        j["sketch"] = sketchBody ? detail::sketchJson(*t.sketch) : Json::object();
    if (t.age)
        j["age"] = *t.age;
    return j;
}

// Version 2 only when the file needs it (a sketched tree), so version 1 files save as they were.
int formatVersion(const Scene& s)
{
    for (const Tree& t : s.trees)
        if (t.sketch)
            return 2;
    return 1;
}

// Where a saved scene's preset paths are read from and written for (SaveOptions::presetFolder).
struct PresetFolders {
    std::filesystem::path from, to;
};

Json toJson(const Scene& s, const std::optional<PresetFolders>& folders = std::nullopt)
{
    Json o = Json::object();
    o["format"] = "sylva-scene";
    o["version"] = formatVersion(s);
    o["seed"] = s.seed;
    if (s.branchBudget != Scene{}.branchBudget)
        o["branchBudget"] = s.branchBudget;
    if (s.light != Light{})
        o["light"] = Json{{"direction", vecJson(s.light.direction)}};
    if (s.terrain != Terrain{})
        o["terrain"] = detail::terrainJson(s.terrain);
    if (s.season)
        o["season"] = *s.season;
    if (!s.cameras.empty()) {
        Json cs = Json::array();
        for (const Camera& c : s.cameras)
            cs.push_back(Json{{"name", c.name}, {"position", vecJson(c.position)}, {"target", vecJson(c.target)}, {"fovY", c.fovY}});
        o["cameras"] = std::move(cs);
    }
    if (!s.species.empty()) {
        Json ss = Json::array();
        for (const Species& sp : s.species)
            ss.push_back(!sp.preset ? speciesBody(sp)
                                    : Json{{"preset", folders ? rebasePresetPath(*sp.preset, folders->from, folders->to)
                                                              : *sp.preset}});
        o["species"] = std::move(ss);
    }
    if (!s.trees.empty()) {
        Json ts = Json::array();
        for (const Tree& t : s.trees)
            ts.push_back(tree(t));
        o["trees"] = std::move(ts);
    }
    if (!s.scatter.empty()) {
        Json ss = Json::array();
        for (const Scatter& sc : s.scatter) {
            Json j = Json::object();
            j["count"] = sc.count;
            if (sc.seed)
                j["seed"] = *sc.seed;
            j["firstId"] = sc.firstId;
            if (sc.area)
                j["area"] = Json{{"center", vecJson(sc.area->center)}, {"size", vecJson(sc.area->size)}};
            j["minDistance"] = sc.minDistance;
            Json w = Json::object();
            for (const SpeciesWeight& x : sc.species)
                w[x.species] = x.weight;
            j["species"] = std::move(w);
            if (!sc.exclude.empty()) {
                Json ex = Json::array();
                for (uint32_t id : sc.exclude)
                    ex.push_back(id);
                j["exclude"] = std::move(ex);
            }
            ss.push_back(std::move(j));
        }
        o["scatter"] = std::move(ss);
    }
    if (!s.understory.empty())
        o["understory"] = detail::understoryJson(s.understory);
    if (!s.paint.empty()) {
        Json ps = Json::array();
        for (const Stroke& st : s.paint)
            ps.push_back(detail::strokeJson(st));
        o["paint"] = std::move(ps);
    }
    if (s.wind)
        o["wind"] = detail::windJson(*s.wind);
    if (s.sky)
        o["sky"] = detail::skyJson(*s.sky);
    return o;
}

std::string scalar(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

bool isScalarArray(const Json& j)
{
    if (!j.is_array())
        return false;
    for (const Json& e : j)
        if (e.is_structured())
            return false;
    return true;
}

// An array of numbers (or of such arrays, like a drawn line) stays on one line.
bool isInline(const Json& j)
{
    if (!j.is_array())
        return false;
    for (const Json& e : j)
        if (e.is_object() || (e.is_array() && !isScalarArray(e)))
            return false;
    return true;
}

void print(const Json& j, int indent, std::string& out)
{
    if (isInline(j)) {
        out += '[';
        for (size_t i = 0; i < j.size(); ++i) {
            if (i)
                out += ", ";
            if (j[i].is_array())
                print(j[i], indent, out);
            else
                out += scalar(j[i]);
        }
        out += ']';
        return;
    }
    if (!j.is_structured()) {
        out += scalar(j);
        return;
    }
    if (j.empty()) {
        out += j.is_object() ? "{}" : "[]";
        return;
    }
    const std::string pad(size_t(indent + 2), ' ');
    out += j.is_object() ? "{\n" : "[\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
        out += pad;
        if (j.is_object()) {
            out += scalar(Json(it.key()));
            out += ": ";
        }
        print(*it, indent + 2, out);
        out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out.append(size_t(indent), ' ');
    out += j.is_object() ? '}' : ']';
}

std::string text(const Json& j)
{
    std::string out;
    print(j, 0, out);
    out += '\n';
    return out;
}

} // namespace

namespace detail {

nlohmann::json treeJson(const Tree& t, bool sketchBody) { return nlohmann::json(tree(t, sketchBody)); }

nlohmann::json volumeJson(const Volume& v) { return nlohmann::json(volume(v)); }

nlohmann::json speciesJson(const Species& s) { return nlohmann::json(speciesBody(s)); }

} // namespace detail

std::string serializeScene(const Scene& scene) { return text(toJson(scene)); }

std::string serializeSpeciesFile(const Species& species)
{
    Json o = Json::object();
    o["format"] = "sylva-species";
    o["version"] = 1;
    o["species"] = speciesBody(species);
    return text(o);
}

WriteResult saveScene(const Scene& scene, const std::filesystem::path& path, const SaveOptions& options)
{
    std::optional<PresetFolders> folders;
    if (options.presetFolder)
        folders = PresetFolders{*options.presetFolder, path.parent_path()};
    std::string bytes;
    try {
        bytes = text(toJson(scene, folders));
    } catch (const std::exception& e) {
        return {false, std::string("cannot serialize the scene: ") + e.what()};
    }
    return writeFileAtomic(path, bytes, {.failAfterBytes = options.failAfterBytes});
}

} // namespace scene
