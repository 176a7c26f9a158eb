// The growth-parameter table, walked row by row: every parameter set to a value other than its default
// sets its own member alone, survives load -> save -> load and a setVolumeParams edit (also in its
// script form), and an out-of-range value is refused naming its JSON pointer. A new row is covered
// without touching this file.
#include "growth/scene/command_json.h"
#include "growth/scene/edit_command.h"
#include "growth/scene/growth_param_table.h"
#include "growth/scene/overloaded.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using scene::GrowthParam;
using scene::GrowthParams;

using scene::Overloaded;

// A point a fraction t (in (0, 1), so open ends are fine) of the way through the row's bounds.
double at(const GrowthParam& row, double t) { return row.bounds.lo + t * (row.bounds.hi - row.bounds.lo); }

// The defaults with this row alone set to a value inside its bounds; `ranged`: a Range row gets
// min < max (a template's), else min == max (a volume's).
GrowthParams sample(const GrowthParam& row, bool ranged)
{
    GrowthParams g;
    std::visit(Overloaded{
                   [&](double* x) { *x = at(row, *x == at(row, 0.37) ? 0.61 : 0.37); },
                   [&](int* x) { *x = int(std::lround(at(row, *x == int(std::lround(at(row, 0.37))) ? 0.7 : 0.37))); },
                   [&](scene::IntRange* x) { *x = {int(at(row, 0.2)), int(at(row, 0.4))}; },
                   [&](scene::Range* x) { *x = {at(row, 0.2), ranged ? at(row, 0.6) : at(row, 0.2)}; },
                   [&](scene::Vec3* x) { *x = {at(row, 0.2), at(row, 0.5), at(row, 0.8)}; },
               },
               row.member(g));
    return g;
}

// One species (template params `t`) and one explicit tree of one volume (params `v`).
scene::Scene sceneWith(const GrowthParams& t, const GrowthParams& v)
{
    scene::Scene s;
    s.branchBudget = 1000000;
    scene::Species species;
    species.name = "s";
    species.volumes.push_back({});
    species.volumes[0].params = t;
    s.species.push_back(species);
    scene::Tree tree;
    tree.id = 1;
    tree.volumes.push_back({});
    tree.volumes[0].shape = scene::Frustum{{0, 0, 0}, {0, 5, 0}, 2, 1};
    tree.volumes[0].params = v;
    s.trees.push_back(tree);
    return s;
}

std::string errorsOf(const std::vector<scene::LoadError>& errors)
{
    std::string s;
    for (const scene::LoadError& e : errors)
        s += scene::formatError(e) + "\n";
    return s;
}

bool isVec3(const GrowthParam& row) { return std::holds_alternative<const scene::Vec3*>(row.defaultValue()); }

// A value just past the upper bound, as JSON (a Vec3: its first component).
std::string outOfRange(const GrowthParam& row)
{
    char past[32];
    std::snprintf(past, sizeof past, "%.17g", row.bounds.hiOpen ? row.bounds.hi : row.bounds.hi + 1);
    return isVec3(row) ? "[" + std::string(past) + ", 0, 0]" : std::string(past);
}

TEST(ParamTable, BitsAreRowIndicesAndConversionsMatch)
{
    uint32_t all = 0;
    for (size_t i = 0; i < scene::growthParams().size(); ++i) {
        const GrowthParam& row = scene::growthParams()[i];
        EXPECT_EQ(row.bit(), 1u << i) << row.pointer();
        EXPECT_EQ(scene::findGrowthParam(row.pointer()), &row);
        EXPECT_TRUE(row.typical.lo >= row.bounds.lo && row.typical.hi <= row.bounds.hi) << row.pointer();
        growth::VolumeParams p;
        EXPECT_NO_THROW(row.toGrowth(GrowthParams{}, p)) << row.pointer();
        all |= row.bit();
    }
    EXPECT_EQ(all, scene::kAllParamFields);
}

TEST(ParamTable, EachRowSetsItsOwnMemberAlone)
{
    const GrowthParams defaults;
    for (const GrowthParam& row : scene::growthParams()) {
        const GrowthParams g = sample(row, true);
        EXPECT_FALSE(row.same(g, defaults)) << row.pointer() << ": the sample is the default";
        for (const GrowthParam& other : scene::growthParams())
            EXPECT_TRUE(&other == &row || other.same(g, defaults)) << row.pointer() << " also sets " << other.pointer();
    }
}

TEST(ParamTable, EveryRowSurvivesLoadSaveLoad)
{
    for (const GrowthParam& row : scene::growthParams()) {
        const scene::Scene s = sceneWith(sample(row, true), sample(row, false));
        const std::string text = scene::serializeScene(s);
        EXPECT_NE(text.find('"' + std::string(row.key) + '"'), std::string::npos) << row.pointer() << " not saved";
        scene::LoadResult loaded = scene::parseScene(text, "mem.json");
        ASSERT_TRUE(loaded.scene) << row.pointer() << "\n" << errorsOf(loaded.errors) << text;
        EXPECT_EQ(*loaded.scene, s) << row.pointer();
        EXPECT_EQ(scene::serializeScene(*loaded.scene), text) << row.pointer();
    }
}

TEST(ParamTable, EveryRowSurvivesASetVolumeParamsEditAndItsScript)
{
    const GrowthParams defaults;
    for (const GrowthParam& row : scene::growthParams()) {
        scene::Scene s = sceneWith(defaults, defaults);
        const GrowthParams g = sample(row, false);
        const scene::Command command = scene::SetVolumeParams{1, 0, g, row.bit()};
        scene::ApplyResult r = scene::applyCommand(s, command);
        ASSERT_TRUE(r.ok) << row.pointer() << ": " << r.error.reason;
        const GrowthParams& edited = s.trees[0].volumes[0].params;
        for (const GrowthParam& other : scene::growthParams())
            EXPECT_TRUE(other.same(edited, &other == &row ? g : defaults)) << row.pointer() << " edit, " << other.pointer();

        const scene::Script script{{{scene::ScriptStep::Kind::Apply, command, ""}}};
        const std::string text = scene::serializeScript(script);
        EXPECT_NE(text.find('"' + std::string(row.key) + '"'), std::string::npos) << text;
        scene::ScriptLoadResult back = scene::parseScript(text, "edit.json", s);
        ASSERT_TRUE(back.script) << row.pointer() << "\n" << errorsOf(back.errors) << text;
        ASSERT_EQ(back.script->steps.size(), 1u);
        EXPECT_EQ(back.script->steps[0].command, command) << row.pointer() << "\n" << text;
    }
}

TEST(ParamTable, AnOutOfRangeValueIsRefusedAtItsPointer)
{
    for (const GrowthParam& row : scene::growthParams()) {
        std::string value = outOfRange(row);
        // The row's pointer as nested JSON: {"group": {"key": value}} or {"key": value}.
        std::string params = "\"" + std::string(row.key) + "\": " + value;
        if (!row.group.empty())
            params = "\"" + std::string(row.group) + "\": {" + params + "}";
        const std::string text = R"({"format": "sylva-scene", "version": 1, "trees": [{"id": 1, "position": [0, 0],
            "volumes": [{"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 2, "wt": 1, )" + params + "}]}]}";
        scene::LoadResult r = scene::parseScene(text, "bad.json");
        ASSERT_EQ(r.errors.size(), 1u) << row.pointer() << "\n" << errorsOf(r.errors);
        const std::string where = "/trees/0/volumes/0" + row.pointer() +
                                  (isVec3(row) ? "/0" : "");
        EXPECT_EQ(scene::formatError(r.errors[0]).rfind("bad.json: " + where + ": must be ", 0), 0u)
            << errorsOf(r.errors);
    }
}

} // namespace
