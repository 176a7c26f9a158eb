#include "species_commands.h"

#include "expand.h"
#include "growth_param_table.h"
#include "load_parts.h"
#include "scene_json.h"

#include "growth/volume.h"

#include <algorithm>
#include <cmath>
#include <exception>

namespace scene {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr size_t kMostListed = 8; // ids or names an error lists before "and N more"

bool fail(ApplyResult& result, const ApplyOptions& o, const std::string& field, std::string reason)
{
    result.error = {o.file, o.pointer + field, std::move(reason)};
    return false;
}

// "a, b, c" of at most kMostListed items, then "and N more".
template <class T, class Text>
std::string listed(const std::vector<T>& items, Text&& text)
{
    std::string s;
    for (size_t i = 0; i < items.size() && i < kMostListed; ++i)
        s += (i ? ", " : "") + text(items[i]);
    if (items.size() > kMostListed)
        s += " and " + std::to_string(items.size() - kMostListed) + " more";
    return s;
}

int speciesIndex(const Scene& scene, const std::string& name)
{
    for (size_t i = 0; i < scene.species.size(); ++i)
        if (scene.species[i].name == name)
            return int(i);
    return -1;
}

bool noSuchSpecies(ApplyResult& result, const ApplyOptions& o, const std::string& field, const Scene& scene,
                   const std::string& name)
{
    std::string has = scene.species.empty() ? "none"
                                            : listed(scene.species, [](const Species& s) { return "\"" + s.name + "\""; });
    return fail(result, o, field, "no species named \"" + name + "\" (the scene has " + has + ")");
}

// The species whose seed name `seedName` is, other than species `skip`; nullptr when it is free.
const Species* seedNameUser(const Scene& scene, std::string_view seedName, int skip)
{
    for (size_t i = 0; i < scene.species.size(); ++i)
        if (int(i) != skip && speciesSeedName(scene.species[i]) == seedName)
            return &scene.species[i];
    return nullptr;
}

bool seedNameFree(ApplyResult& result, const ApplyOptions& o, const std::string& field, const Scene& scene,
                  const Species& s, int skip)
{
    const Species* other = seedNameUser(scene, speciesSeedName(s), skip);
    if (!other)
        return true;
    return fail(result, o, field,
                "\"" + std::string(speciesSeedName(s)) + "\" is the seed name of species \"" + other->name +
                    "\" (its trees' randomness is keyed by it): choose another name");
}

// The species checked with the loader's rules (at options.pointer + field), or nothing after failing.
std::optional<Species> checked(const Scene& scene, const Species& s, const ApplyOptions& o, const std::string& field,
                               ApplyResult& result)
{
    SpeciesCheck check = checkSpecies(scene, s, o.file, o.pointer + field);
    if (check.species)
        return check.species;
    result.error = check.errors[0];
    if (check.errors.size() > 1)
        result.error.reason += " (and " + std::to_string(check.errors.size() - 1) + " more)";
    return std::nullopt;
}

void restoreSpeciesList(Scene& scene, ApplyResult& result)
{
    result.revert.steps.push_back(
        {Revert::Step::Kind::Restore, 0, {}, {}, [old = scene.species](Scene& s) { s.species = old; }});
}

// What uses species `name`: the scatters that may pick it and the explicit trees that name it.
struct SpeciesUsers {
    std::vector<size_t> scatters;
    std::vector<uint32_t> trees;
    std::vector<size_t> strokes; // paint strokes
    bool any() const { return !scatters.empty() || !trees.empty() || !strokes.empty(); }
};

SpeciesUsers usersOf(const Scene& scene, const std::string& name)
{
    SpeciesUsers u;
    for (size_t i = 0; i < scene.scatter.size(); ++i)
        for (const SpeciesWeight& w : scene.scatter[i].species)
            if (w.species == name)
                u.scatters.push_back(i);
    for (const Tree& t : scene.trees)
        if (t.species == name)
            u.trees.push_back(t.id);
    for (size_t i = 0; i < scene.paint.size(); ++i)
        for (const SpeciesWeight& w : scene.paint[i].species)
            if (w.species == name)
                u.strokes.push_back(i);
    return u;
}

// The range [v - spread |v|, v + spread |v|] within b's ends (a height's open end, 0, is never reached:
// spread is at most 0.9).
Range bracket(double v, double spread, Bounds b)
{
    double d = spread * std::abs(v);
    return {std::clamp(v - d, b.lo, b.hi), std::clamp(v + d, b.lo, b.hi)};
}

// Volume 0 and its stacked descendants in order: the levels a species' templates can express.
std::vector<size_t> stackedChain(const std::vector<Volume>& vs)
{
    std::vector<size_t> chain = {0};
    for (size_t i = 1; i < vs.size(); ++i)
        if (vs[i].kind == VolumeKind::Stacked && vs[i].parent == int(chain.back()))
            chain.push_back(i);
    return chain;
}

VolumeTemplate templateOf(const Volume& v, const growth::Volume& g, double spread, std::vector<std::string>& clamped)
{
    VolumeTemplate t;
    const double height = double(g.height);
    const double tilt = std::acos(std::clamp(double(g.axis.y), -1.0, 1.0)) * (180.0 / kPi);
    t.height = bracket(height, spread, {0, 200});
    t.bottomWidth = bracket(double(g.wb), spread, detail::kWidth);
    t.topWidth = bracket(double(g.wt), spread, detail::kWidth);
    t.tilt = bracket(tilt, spread, {0, 60});
    if (height > 200)
        clamped.push_back("height " + detail::num(height) + " m");
    if (tilt > 60)
        clamped.push_back("tilt " + detail::num(tilt) + " degrees");
    t.params = v.params;
    for (const GrowthParam& row : growthParams()) {
        ParamRef ref = row.member(t.params);
        if (Range** r = std::get_if<Range*>(&ref))
            **r = bracket((*r)->min, spread, row.bounds);
    }
    return t;
}

} // namespace

SpeciesCheck checkSpecies(const Scene& scene, const Species& species, const std::string& fileName,
                          const std::string& pointer)
{
    SpeciesCheck out;
    try {
        const detail::Json j = detail::speciesJson(species);
        detail::Reader r(fileName, out.errors);
        Species back;
        detail::readSpeciesBody(r, j, pointer, scene.branchBudget, back);
        if (out.errors.empty()) {
            back.preset = species.preset;
            out.species = std::move(back);
        }
    } catch (const std::exception& e) {
        out.errors.push_back({fileName, pointer, std::string("internal error while checking a species: ") + e.what()});
    }
    return out;
}

DerivedSpecies speciesFromTree(const Scene& scene, uint32_t id, const std::string& name, double spread)
{
    DerivedSpecies out;
    UniqueTreeResult u = uniqueTree(scene, id);
    if (!u.tree) {
        out.error = u.errors.empty() ? "no tree with id " + std::to_string(id) : u.errors[0].reason;
        return out;
    }
    const Tree& tree = *u.tree;
    if (tree.volumes.empty()) {
        out.error = "tree " + std::to_string(id) + " is a sketched tree without growth volumes: nothing to derive from";
        return out;
    }
    const std::vector<growth::Volume> grown = toGrowthVolumes(tree.volumes);
    std::vector<size_t> chain = stackedChain(tree.volumes);
    std::vector<std::string> notes;
    if (chain.size() < tree.volumes.size())
        notes.push_back("left out " + std::to_string(tree.volumes.size() - chain.size()) +
                        " volumes off the stacked chain (independent volumes and what grows on them): species "
                        "templates only stack");
    if (chain.size() > detail::kMaxTemplates) {
        notes.push_back("kept the lowest " + std::to_string(detail::kMaxTemplates) + " of its " +
                        std::to_string(chain.size()) + " stacked levels");
        chain.resize(detail::kMaxTemplates);
    }
    Species s;
    s.name = name;
    s.stackCount = {int(chain.size()), int(chain.size())};
    std::vector<std::string> clamped;
    for (size_t i : chain)
        s.volumes.push_back(templateOf(tree.volumes[i], grown[i], spread, clamped));
    if (!clamped.empty())
        notes.push_back("limited " + listed(clamped, [](const std::string& x) { return x; }) +
                        " to what a species allows (200 m, 60 degrees)");
    if (const Species* own = tree.species ? findSpecies(scene, *tree.species) : nullptr)
        s.bark = own->bark;
    for (const std::string& n : notes)
        out.note += (out.note.empty() ? "" : "; ") + n;
    out.species = std::move(s);
    return out;
}

bool applySpecies(Scene& scene, const AddSpecies& c, const ApplyOptions& o, ApplyResult& result)
{
    const std::string field = c.species.preset ? "/preset" : "/species/name";
    if (findSpecies(scene, c.species.name))
        return fail(result, o, field, "a species named \"" + c.species.name + "\" exists already");
    if (!seedNameFree(result, o, field, scene, c.species, -1))
        return false;
    std::optional<Species> s = checked(scene, c.species, o, "/species", result);
    if (!s)
        return false;
    restoreSpeciesList(scene, result);
    scene.species.push_back(std::move(*s));
    return true;
}

bool applySpecies(Scene& scene, const SetSpecies& c, const ApplyOptions& o, ApplyResult& result)
{
    const int i = speciesIndex(scene, c.species.name);
    if (i < 0)
        return noSuchSpecies(result, o, "/species/name", scene, c.species.name);
    if (!seedNameFree(result, o, "/species/seedName", scene, c.species, i))
        return false;
    std::optional<Species> s = checked(scene, c.species, o, "/species", result);
    if (!s)
        return false;
    s->preset.reset(); // edited: the scene holds it inline now, or saving would lose the edit
    result.revert.steps.push_back({Revert::Step::Kind::Restore, 0, {}, {},
                                   [i, old = scene.species[size_t(i)]](Scene& sc) { sc.species[size_t(i)] = old; }});
    scene.species[size_t(i)] = std::move(*s);
    return true;
}

bool applySpecies(Scene& scene, const RenameSpecies& c, const ApplyOptions& o, ApplyResult& result)
{
    const int i = speciesIndex(scene, c.name);
    if (i < 0)
        return noSuchSpecies(result, o, "/name", scene, c.name);
    if (!detail::validSpeciesName(c.to))
        return fail(result, o, "/to", "species names are 1-64 characters of A-Z a-z 0-9 _ -, got \"" + c.to + "\"");
    if (c.to == c.name)
        return fail(result, o, "/to", "the species is named \"" + c.to + "\" already");
    if (findSpecies(scene, c.to))
        return fail(result, o, "/to", "a species named \"" + c.to + "\" exists already");
    Species renamed = scene.species[size_t(i)];
    renamed.seedName = std::string(speciesSeedName(renamed)); // its trees keep their randomness
    renamed.name = c.to;
    if (renamed.seedName == renamed.name)
        renamed.seedName.reset(); // renamed back: the name says it again
    renamed.preset.reset();       // the preset file holds the old name: the scene holds it inline now

    std::vector<size_t> trees;
    for (size_t t = 0; t < scene.trees.size(); ++t)
        if (scene.trees[t].species == c.name)
            trees.push_back(t);
    std::vector<std::pair<size_t, std::vector<SpeciesWeight>>> weights, strokes;
    const SpeciesUsers users = usersOf(scene, c.name);
    for (size_t k : users.scatters)
        weights.push_back({k, scene.scatter[k].species});
    for (size_t k : users.strokes)
        strokes.push_back({k, scene.paint[k].species});
    result.revert.steps.push_back({Revert::Step::Kind::Restore, 0, {}, {},
                                   [i, old = scene.species[size_t(i)], trees, weights, strokes](Scene& sc) {
                                       sc.species[size_t(i)] = old;
                                       for (size_t t : trees)
                                           sc.trees[t].species = old.name;
                                       for (const auto& [k, w] : weights)
                                           sc.scatter[k].species = w;
                                       for (const auto& [k, w] : strokes)
                                           sc.paint[k].species = w;
                                   }});
    scene.species[size_t(i)] = std::move(renamed);
    for (size_t t : trees)
        scene.trees[t].species = c.to;
    auto rename = [&](std::vector<SpeciesWeight>& w) {
        for (SpeciesWeight& x : w)
            if (x.species == c.name)
                x.species = c.to;
        // Sorted by name, as the loader gives them (the draw order is by seed name: scatter_plan.cpp, paint.cpp).
        std::sort(w.begin(), w.end(), [](const SpeciesWeight& a, const SpeciesWeight& b) { return a.species < b.species; });
    };
    for (const auto& entry : weights)
        rename(scene.scatter[entry.first].species);
    for (const auto& entry : strokes)
        rename(scene.paint[entry.first].species);
    return true;
}

bool applySpecies(Scene& scene, const DeleteSpecies& c, const ApplyOptions& o, ApplyResult& result)
{
    const int i = speciesIndex(scene, c.name);
    if (i < 0)
        return noSuchSpecies(result, o, "/name", scene, c.name);
    SpeciesUsers users = usersOf(scene, c.name);
    if (users.any()) {
        std::string what;
        if (!users.scatters.empty())
            what = (users.scatters.size() == 1 ? "scatter " : "scatters ") +
                   listed(users.scatters, [](size_t k) { return std::to_string(k); });
        if (!users.trees.empty())
            what += (what.empty() ? "" : " and ") + std::string(users.trees.size() == 1 ? "tree " : "trees ") +
                    listed(users.trees, [](uint32_t id) { return std::to_string(id); });
        if (!users.strokes.empty())
            what += (what.empty() ? "" : " and ") + std::string(users.strokes.size() == 1 ? "paint stroke " : "paint strokes ") +
                    listed(users.strokes, [](size_t k) { return std::to_string(k); });
        return fail(result, o, "/name",
                    "species \"" + c.name + "\" is still used by " + what +
                        ": give them another species or delete them first");
    }
    restoreSpeciesList(scene, result);
    scene.species.erase(scene.species.begin() + i);
    return true;
}

bool applySpecies(Scene& scene, const DeriveSpecies& c, const ApplyOptions& o, ApplyResult& result)
{
    if (!detail::validSpeciesName(c.name))
        return fail(result, o, "/name", "species names are 1-64 characters of A-Z a-z 0-9 _ -, got \"" + c.name + "\"");
    if (findSpecies(scene, c.name))
        return fail(result, o, "/name", "a species named \"" + c.name + "\" exists already");
    if (!(c.spread >= 0 && c.spread <= kMaxDeriveSpread))
        return fail(result, o, "/spread", "must be in [0, " + detail::num(kMaxDeriveSpread) + "], got " + detail::num(c.spread));
    DerivedSpecies d = speciesFromTree(scene, c.tree, c.name, c.spread);
    if (!d.species)
        return fail(result, o, "/tree", d.error);
    if (!seedNameFree(result, o, "/name", scene, *d.species, -1))
        return false;
    std::optional<Species> s = checked(scene, *d.species, o, "", result);
    if (!s)
        return false;
    restoreSpeciesList(scene, result);
    scene.species.push_back(std::move(*s));
    result.note = std::move(d.note);
    return true;
}

} // namespace scene
