// The species commands (addSpecies, setSpecies, renameSpecies, deleteSpecies, deriveSpecies): a species
// edit regrows exactly its trees and equals a scene written with the edited species from the start,
// for 1 and 2 threads; undo and redo; rename keeps every tree; delete is refused while used; presets,
// duplicates, bad commands and the script forms.
#include "growth/scene/command_json.h"
#include "growth/scene/edit_history.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"
#include "growth/scene/species_commands.h"
#include "growth/scene/species_preset.h"
#include "growth/forest_grower.h"
#include "growth/tree_hash.h"

#include "edit_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <limits>
#include <map>
#include <set>
#include <unistd.h>

namespace {

using sylva::edit_testing::grownHashes;
using sylva::edit_testing::loadFile;
using sylva::edit_testing::source;

scene::ApplyResult apply(scene::Scene& s, const scene::Command& c)
{
    scene::ApplyResult r = scene::applyCommand(s, c, {.file = "edit", .pointer = "/c"});
    EXPECT_TRUE(r.ok) << scene::formatError(r.error);
    return r;
}

// Applies a command that must fail: the Document stays equal and the error says `reasonPart`.
void expectRejected(scene::Scene& s, const scene::Command& c, const std::string& pointer, const std::string& reasonPart)
{
    const scene::Scene before = s;
    scene::ApplyResult r = scene::applyCommand(s, c, {.file = "edit", .pointer = "/c"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(s, before);
    EXPECT_TRUE(r.revert.steps.empty());
    EXPECT_EQ(r.error.file, "edit");
    EXPECT_EQ(r.error.pointer, pointer);
    EXPECT_NE(r.error.reason.find(reasonPart), std::string::npos) << r.error.reason;
}

// Every tree grown by growth::ForestGrower with `threads` workers, by id.
std::map<uint32_t, uint64_t> forestHashes(const scene::Scene& s, int threads)
{
    scene::ExpandResult e = scene::expandScene(s);
    EXPECT_TRUE(e.errors.empty()) << (e.errors.empty() ? "" : scene::formatError(e.errors[0]));
    std::vector<growth::TreeSpec> specs;
    for (const scene::ExpandedTree& t : e.trees)
        specs.push_back(t.spec);
    std::vector<growth::TreeResult> results;
    growth::ForestOptions options;
    options.threads = threads;
    growth::ForestGrower().grow(specs, results, options);
    std::map<uint32_t, uint64_t> out;
    for (size_t i = 0; i < e.trees.size(); ++i)
        out[e.trees[i].id] = growth::hashTree(results[i]);
    return out;
}

const scene::Species& speciesNamed(const scene::Scene& s, const std::string& name)
{
    const scene::Species* sp = scene::findSpecies(s, name);
    EXPECT_TRUE(sp) << "no species " << name;
    static const scene::Species none;
    return sp ? *sp : none;
}

// Broadleaf with wider bottoms: what a slider drag on its bottom width sends.
scene::SetSpecies widerBroadleaf(const scene::Scene& s)
{
    scene::Species edited = speciesNamed(s, "broadleaf");
    for (scene::VolumeTemplate& t : edited.volumes)
        t.bottomWidth = {t.bottomWidth.min + 0.5, t.bottomWidth.max + 1.0};
    return {edited};
}

// A folder of its own, holding a copy of the shipped species presets under species/.
class PresetDir {
public:
    PresetDir()
    {
        path_ = std::filesystem::temp_directory_path() /
                ("sylva-species-" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
        std::filesystem::copy(source("scenes/species"), path_ / "species");
    }
    ~PresetDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    PresetDir(const PresetDir&) = delete;
    PresetDir& operator=(const PresetDir&) = delete;
    std::filesystem::path operator/(const std::string& rel) const { return path_ / rel; }

private:
    std::filesystem::path path_;
};

// The default forest, its trees grown once for the tests that compare against it.
class DefaultForest : public testing::Test {
protected:
    static void SetUpTestSuite()
    {
        forest_ = new scene::Scene(loadFile("scenes/forest.json"));
        hashes_ = new std::map<uint32_t, uint64_t>(grownHashes(*forest_));
    }
    static void TearDownTestSuite()
    {
        delete forest_;
        delete hashes_;
    }
    static const scene::Scene& forest() { return *forest_; }
    static const std::map<uint32_t, uint64_t>& hashes() { return *hashes_; }

private:
    static scene::Scene* forest_;
    static std::map<uint32_t, uint64_t>* hashes_;
};

scene::Scene* DefaultForest::forest_ = nullptr;
std::map<uint32_t, uint64_t>* DefaultForest::hashes_ = nullptr;

// ---- setSpecies ----

TEST_F(DefaultForest, EditingASpeciesRegrowsExactlyItsTrees)
{
    scene::Scene doc = forest();
    const scene::ExpandResult before = scene::expandScene(doc);
    std::vector<uint32_t> broadleaf;
    for (const scene::ExpandedTree& t : before.trees)
        if (t.species == "broadleaf")
            broadleaf.push_back(t.id);
    ASSERT_GT(broadleaf.size(), 50u);

    scene::ApplyResult r = apply(doc, widerBroadleaf(doc));
    EXPECT_TRUE(r.wholeScene);
    EXPECT_TRUE(r.touched.empty());
    EXPECT_FALSE(speciesNamed(doc, "broadleaf").preset) << "an edited preset species is held inline";
    EXPECT_EQ(scene::changedTrees(before.trees, scene::expandScene(doc).trees), broadleaf);

    const std::map<uint32_t, uint64_t> after = grownHashes(doc);
    ASSERT_EQ(after.size(), hashes().size());
    const std::set<uint32_t> edited(broadleaf.begin(), broadleaf.end());
    for (const auto& [id, hash] : hashes()) {
        if (edited.count(id))
            EXPECT_NE(after.at(id), hash) << "broadleaf tree " << id << " did not regrow";
        else
            EXPECT_EQ(after.at(id), hash) << "tree " << id << " of another species changed";
    }
}

TEST_F(DefaultForest, AnEditedSpeciesGivesTheForestOfASceneWrittenWithIt)
{
    scene::Scene doc = forest();
    apply(doc, widerBroadleaf(doc));
    PresetDir dir;
    const std::filesystem::path file = dir / "edited.json";
    ASSERT_TRUE(scene::saveScene(doc, file).ok);
    scene::LoadResult loaded = scene::loadScene(file);
    ASSERT_TRUE(loaded.scene) << scene::formatError(loaded.errors[0]);
    EXPECT_EQ(*loaded.scene, doc);
    const std::map<uint32_t, uint64_t> edited1 = forestHashes(doc, 1);
    EXPECT_EQ(forestHashes(doc, 2), edited1);
    EXPECT_EQ(forestHashes(*loaded.scene, 1), edited1);
    EXPECT_EQ(forestHashes(*loaded.scene, 2), edited1);
    EXPECT_EQ(edited1, grownHashes(doc));
}

TEST_F(DefaultForest, UndoRestoresTheDocumentAndRedoTheEdit)
{
    scene::Scene doc = forest();
    scene::EditHistory history;
    const scene::SetSpecies edit = widerBroadleaf(doc);
    ASSERT_TRUE(history.apply(doc, edit).ok);
    const scene::Scene edited = doc;
    scene::HistoryStep undo = history.undo(doc);
    ASSERT_TRUE(undo.ok);
    EXPECT_TRUE(undo.wholeScene);
    EXPECT_EQ(doc, forest());
    EXPECT_EQ(grownHashes(doc), hashes());
    ASSERT_TRUE(history.redo(doc).ok);
    EXPECT_EQ(doc, edited);
}

// ---- renameSpecies ----

TEST_F(DefaultForest, RenameKeepsEveryTreeAndItsReferences)
{
    scene::Scene doc = forest();
    // "zbirch" sorts after every other name: the scatter's weights reorder, its picks must not.
    apply(doc, scene::RenameSpecies{"birch", "zbirch"});
    apply(doc, scene::RenameSpecies{"broadleaf", "aaOak"});
    EXPECT_EQ(speciesNamed(doc, "zbirch").seedName, "birch");
    EXPECT_FALSE(speciesNamed(doc, "zbirch").preset);
    EXPECT_EQ(doc.trees[1].species, "zbirch");
    EXPECT_EQ(doc.trees[0].species, "aaOak");
    const std::vector<scene::SpeciesWeight>& w = doc.scatter[0].species;
    ASSERT_EQ(w.size(), 4u);
    EXPECT_EQ(w[0].species, "aaOak");
    EXPECT_EQ(w[0].weight, 4);
    EXPECT_EQ(w[3].species, "zbirch");
    EXPECT_EQ(w[3].weight, 2);

    EXPECT_EQ(grownHashes(doc), hashes());
    const scene::ExpandResult before = scene::expandScene(forest());
    const scene::ExpandResult after = scene::expandScene(doc);
    ASSERT_EQ(before.trees.size(), after.trees.size());
    for (size_t i = 0; i < before.trees.size(); ++i) {
        const std::string& was = before.trees[i].species;
        EXPECT_EQ(after.trees[i].species, was == "birch" ? "zbirch" : was == "broadleaf" ? "aaOak" : was);
        EXPECT_EQ(after.trees[i].position, before.trees[i].position);
        EXPECT_EQ(after.trees[i].templateKey, before.trees[i].templateKey);
    }

    PresetDir dir;
    ASSERT_TRUE(scene::saveScene(doc, dir / "renamed.json").ok);
    scene::LoadResult loaded = scene::loadScene(dir / "renamed.json");
    ASSERT_TRUE(loaded.scene) << scene::formatError(loaded.errors[0]);
    EXPECT_EQ(*loaded.scene, doc);

    // Renamed back, the seed name goes: only the preset reference is not restored.
    apply(doc, scene::RenameSpecies{"zbirch", "birch"});
    EXPECT_FALSE(speciesNamed(doc, "birch").seedName);
}

TEST(RenameSpecies, VariantTemplatesKeepTheirSeeds)
{
    scene::Scene doc = loadFile("scenes/forest_100k.json");
    doc.scatter[0].count = 200;
    ASSERT_GT(doc.species[0].variants, 0);
    const std::map<uint32_t, uint64_t> before = grownHashes(doc);
    const scene::ExpandResult expandedBefore = scene::expandScene(doc);
    for (size_t i = 0; i < doc.species.size(); ++i)
        apply(doc, scene::RenameSpecies{doc.species[i].name, "zz" + std::to_string(9 - i)});
    const scene::ExpandResult expandedAfter = scene::expandScene(doc);
    ASSERT_EQ(expandedAfter.trees.size(), expandedBefore.trees.size());
    for (size_t i = 0; i < expandedBefore.trees.size(); ++i) {
        EXPECT_EQ(expandedAfter.trees[i].variant, expandedBefore.trees[i].variant);
        EXPECT_EQ(expandedAfter.trees[i].templateKey, expandedBefore.trees[i].templateKey);
    }
    EXPECT_EQ(grownHashes(doc), before);
    // And a renamed renamed species keeps its first name as the seed name.
    const std::string first = std::string(scene::speciesSeedName(doc.species[0]));
    apply(doc, scene::RenameSpecies{doc.species[0].name, "again"});
    EXPECT_EQ(doc.species[0].seedName, first);
}

// ---- deleteSpecies, addSpecies ----

TEST_F(DefaultForest, DeleteIsRefusedWhileUsedAndAllowedAfter)
{
    scene::Scene doc = forest();
    expectRejected(doc, scene::DeleteSpecies{"birch"}, "/c/name",
                   "species \"birch\" is still used by scatter 0 and tree 2");
    expectRejected(doc, scene::DeleteSpecies{"poplar"}, "/c/name", "still used by scatter 0:");
    expectRejected(doc, scene::DeleteSpecies{"larch"}, "/c/name", "no species named \"larch\"");

    // Once nothing uses it, it goes; undo puts it back in its place.
    doc.scatter.clear();
    doc.trees.erase(doc.trees.begin() + 1); // tree 2, the birch
    const scene::Scene unused = doc;
    scene::EditHistory history;
    ASSERT_TRUE(history.apply(doc, scene::DeleteSpecies{"birch"}).ok);
    EXPECT_FALSE(scene::findSpecies(doc, "birch"));
    EXPECT_EQ(doc.species.size(), 3u);
    ASSERT_TRUE(history.undo(doc).ok);
    EXPECT_EQ(doc, unused);
}

TEST(AddSpecies, FromAPresetKeepsTheReference)
{
    PresetDir dir;
    scene::Scene doc = loadFile("scenes/paper/fig3_two_line.json");
    const std::string script = R"({"format": "sylva-script", "version": 1, "commands": [
        {"op": "addSpecies", "preset": "species/birch.json"},
        {"op": "addTree", "tree": {"id": 7, "position": [3, 3], "species": "birch"}}]})";
    scene::ScriptLoadResult loaded = scene::parseScript(script, (dir / "s.json").string(), doc);
    ASSERT_TRUE(loaded.script) << scene::formatError(loaded.errors[0]);
    for (const scene::ScriptStep& step : loaded.script->steps)
        apply(doc, step.command);
    const scene::Species& birch = speciesNamed(doc, "birch");
    EXPECT_EQ(birch.preset, "species/birch.json");
    scene::SpeciesLoadResult preset = scene::loadSpeciesFile(source("scenes/species/birch.json"));
    ASSERT_TRUE(preset.species);
    scene::Species content = birch;
    content.preset.reset();
    EXPECT_EQ(content, *preset.species);
    EXPECT_NE(scene::serializeScene(doc).find(R"("preset": "species/birch.json")"), std::string::npos)
        << "saving writes only the reference";
    EXPECT_EQ(scene::serializeScene(doc).find(R"("name": "birch")"), std::string::npos);
    ASSERT_TRUE(scene::saveScene(doc, dir / "with_birch.json").ok);
    scene::LoadResult back = scene::loadScene(dir / "with_birch.json");
    ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.scene, doc);

    // A preset that is not there is named at the command's pointer.
    std::vector<scene::LoadError> errors =
        scene::parseScript(R"({"format": "sylva-script", "version": 1, "commands": [{"op": "addSpecies", "preset": "species/larch.json"}]})",
                           (dir / "s.json").string(), doc)
            .errors;
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].pointer, "/commands/0/preset");
    EXPECT_NE(errors[0].reason.find("larch.json: cannot open"), std::string::npos) << errors[0].reason;
}

TEST_F(DefaultForest, ADuplicateIsACopyUnderANewName)
{
    scene::Scene doc = forest();
    scene::Species copy = speciesNamed(doc, "broadleaf");
    copy.name = "broadleaf2";
    copy.preset.reset(); // the preset file names the original
    scene::ApplyResult r = apply(doc, scene::AddSpecies{copy});
    EXPECT_TRUE(r.wholeScene);
    EXPECT_EQ(scene::changedTrees(scene::expandScene(forest()).trees, scene::expandScene(doc).trees),
              std::vector<uint32_t>{}) << "a new species changes no tree";
    // A tree of the copy grows exactly as the same tree of the original (a unique species: its own seed).
    scene::Tree tree = forest().trees[0];
    tree.id = 50;
    tree.seed = scene::treeSeed(forest(), forest().trees[0]);
    tree.species = "broadleaf2";
    apply(doc, scene::AddTree{tree});
    EXPECT_EQ(grownHashes(doc).at(50), hashes().at(1));

    PresetDir dir;
    ASSERT_TRUE(scene::saveScene(doc, dir / "dup.json").ok);
    scene::LoadResult back = scene::loadScene(dir / "dup.json");
    ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.scene, doc);
}

// ---- bad commands ----

TEST_F(DefaultForest, BadSpeciesCommandsLeaveTheDocumentUnchanged)
{
    scene::Scene doc = forest();
    scene::Species unknown = speciesNamed(doc, "birch");
    unknown.name = "larch";
    expectRejected(doc, scene::SetSpecies{unknown}, "/c/species/name",
                   "no species named \"larch\" (the scene has \"broadleaf\", \"conifer\", \"birch\", \"poplar\")");
    expectRejected(doc, scene::AddSpecies{speciesNamed(doc, "birch")}, "/c/preset", "a species named \"birch\" exists already");
    scene::Species inlineBirch = speciesNamed(doc, "birch");
    inlineBirch.preset.reset();
    expectRejected(doc, scene::AddSpecies{inlineBirch}, "/c/species/name", "exists already");

    scene::Species nan = speciesNamed(doc, "broadleaf");
    nan.volumes[1].bottomWidth.max = std::numeric_limits<double>::quiet_NaN();
    expectRejected(doc, scene::SetSpecies{nan}, "/c/species/volumes/1/bottomWidth/1", "must be in [0, 200], got nan");
    scene::Species tooMany = speciesNamed(doc, "broadleaf");
    tooMany.stackCount = {1, 3};
    expectRejected(doc, scene::SetSpecies{tooMany}, "/c/species/stackCount", "max 3 exceeds the 2 volume templates");
    scene::Species none = speciesNamed(doc, "broadleaf");
    none.volumes.clear();
    none.stackCount = {1, 1};
    expectRejected(doc, scene::SetSpecies{none}, "/c/species/volumes", "a species has 1 to 16 volume templates, got 0");
    scene::Species badName = inlineBirch;
    badName.name = "white birch";
    expectRejected(doc, scene::AddSpecies{badName}, "/c/species/name", "1-64 characters");
    scene::Scene small = doc;
    small.branchBudget = 100;
    scene::Species budget = speciesNamed(doc, "broadleaf");
    budget.volumes[0].params.firstBuds = {1, 300};
    expectRejected(small, scene::SetSpecies{budget}, "/c/species/volumes/0/firstBuds", "exceeds the branch budget 100");

    expectRejected(doc, scene::RenameSpecies{"larch", "x"}, "/c/name", "no species named \"larch\"");
    expectRejected(doc, scene::RenameSpecies{"birch", "conifer"}, "/c/to", "a species named \"conifer\" exists already");
    expectRejected(doc, scene::RenameSpecies{"birch", "birch"}, "/c/to", "named \"birch\" already");
    expectRejected(doc, scene::RenameSpecies{"birch", ""}, "/c/to", "1-64 characters");

    // A seed name in use keeps its trees: a new species may not take it as its name.
    apply(doc, scene::RenameSpecies{"birch", "silverBirch"});
    scene::Species another = inlineBirch; // named "birch", which now seeds silverBirch's trees
    expectRejected(doc, scene::AddSpecies{another}, "/c/species/name",
                   "\"birch\" is the seed name of species \"silverBirch\"");
    expectRejected(doc, scene::DeriveSpecies{.tree = 1, .name = "birch"}, "/c/name", "is the seed name");

    expectRejected(doc, scene::DeriveSpecies{.tree = 99999, .name = "mine"}, "/c/tree", "no tree with id 99999");
    expectRejected(doc, scene::DeriveSpecies{.tree = 1, .name = "mine", .spread = 1.5}, "/c/spread", "must be in [0, 0.9]");
    expectRejected(doc, scene::DeriveSpecies{.tree = 1, .name = "conifer"}, "/c/name", "exists already");
}

// ---- deriveSpecies ----

struct LevelValues {
    double height, bottomWidth, topWidth, tilt, gravitropism, phototropism;
};

LevelValues valuesOf(const growth::Volume& g, const scene::GrowthParams& p)
{
    return {double(g.height), double(g.wb), double(g.wt),
            std::acos(std::clamp(double(g.axis.y), -1.0, 1.0)) * (180.0 / 3.14159265358979323846), p.gravitropism.min,
            p.phototropism.min};
}

// Inside [min, max] up to float rounding (expansion draws floats).
::testing::AssertionResult within(double v, const scene::Range& r, const char* what)
{
    const double slack = 1e-5 * std::max({1.0, std::abs(r.min), std::abs(r.max)});
    if (v >= r.min - slack && v <= r.max + slack)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << what << " " << v << " outside [" << r.min << ", " << r.max << "]";
}

void expectBracketed(const LevelValues& v, const scene::VolumeTemplate& t)
{
    EXPECT_TRUE(within(v.height, t.height, "height"));
    EXPECT_TRUE(within(v.bottomWidth, t.bottomWidth, "bottomWidth"));
    EXPECT_TRUE(within(v.topWidth, t.topWidth, "topWidth"));
    EXPECT_TRUE(within(v.tilt, t.tilt, "tilt"));
    EXPECT_TRUE(within(v.gravitropism, t.params.gravitropism, "gravitropism"));
    EXPECT_TRUE(within(v.phototropism, t.params.phototropism, "phototropism"));
}

// Derives a species from tree `id` of `doc`, checks its ranges bracket the tree and every tree of it.
scene::Species deriveAndCheck(scene::Scene& doc, uint32_t id, size_t levels, const std::string& note)
{
    const scene::Scene before = doc;
    scene::UniqueTreeResult source = scene::uniqueTree(doc, id);
    EXPECT_TRUE(source.tree);
    scene::ApplyResult r = apply(doc, scene::DeriveSpecies{.tree = id, .name = "derived", .spread = 0.2});
    EXPECT_TRUE(r.wholeScene);
    EXPECT_NE(r.note.find(note), std::string::npos) << r.note;
    EXPECT_EQ(note.empty(), r.note.empty()) << r.note;
    scene::Scene withoutIt = doc;
    withoutIt.species.pop_back();
    EXPECT_EQ(withoutIt, before) << "the tree and the rest of the Document are unchanged";
    const scene::Species species = speciesNamed(doc, "derived");
    EXPECT_EQ(species.volumes.size(), levels);
    EXPECT_EQ(species.stackCount, (scene::IntRange{int(levels), int(levels)}));
    EXPECT_EQ(species.variants, 0);
    if (!source.tree || species.volumes.size() != levels)
        return species;

    // The source tree's own values lie inside the ranges, which are not empty.
    const std::vector<growth::Volume> grown = scene::toGrowthVolumes(source.tree->volumes);
    const std::vector<scene::Volume>& vs = source.tree->volumes;
    std::vector<size_t> chain = {0}; // volume 0 and the volumes stacked on it, level by level
    for (size_t v = 1; v < vs.size(); ++v)
        if (vs[v].kind == scene::VolumeKind::Stacked && vs[v].parent == int(chain.back()))
            chain.push_back(v);
    EXPECT_EQ(chain.size(), levels);
    for (size_t k = 0; k < levels && k < chain.size(); ++k) {
        const size_t v = chain[k];
        expectBracketed(valuesOf(grown[v], source.tree->volumes[v].params), species.volumes[k]);
        EXPECT_LT(species.volumes[k].height.min, species.volumes[k].height.max);
        EXPECT_EQ(species.volumes[k].params.firstBuds, source.tree->volumes[v].params.firstBuds);
    }
    // Every tree of the species, whatever its seed, draws inside them.
    for (uint64_t seed = 1; seed <= 300; ++seed) {
        std::vector<scene::Volume> drawn = scene::speciesTreeVolumes(species, seed);
        std::vector<growth::Volume> g = scene::toGrowthVolumes(drawn);
        EXPECT_EQ(drawn.size(), levels);
        for (size_t k = 0; k < drawn.size(); ++k)
            expectBracketed(valuesOf(g[k], drawn[k].params), species.volumes[k]);
    }
    // And it grows: an explicit tree of it passes the loader's checks and expands.
    scene::Tree tree;
    tree.id = 900001;
    tree.species = "derived";
    apply(doc, scene::AddTree{tree});
    EXPECT_EQ(scene::expandTree(doc, tree.id).errors.size(), 0u);
    return species;
}

TEST(DeriveSpecies, FromFrustaBracketsTheTreeAndDropsIndependentVolumes)
{
    scene::Scene doc;
    scene::Tree t;
    t.id = 3;
    auto frustum = [](scene::Vec3 cb, scene::Vec3 ct, double wb, double wt) {
        scene::Volume v;
        v.shape = scene::Frustum{cb, ct, wb, wt};
        return v;
    };
    t.volumes.push_back(frustum({0, 0, 0}, {0.3, 4, 0}, 3, 4));
    t.volumes.back().params.gravitropism = {0.25, 0.25};
    t.volumes.back().params.firstBuds = {5, 9};
    t.volumes.push_back(frustum({0.3, 4, 0}, {0, 7, 0.5}, 4, 1.5));
    t.volumes.back().parent = 0;
    t.volumes.back().params.phototropism = {0.4, 0.4};
    scene::Volume side = frustum({0, 1, 0}, {2, 2, 0}, 1, 1);
    side.kind = scene::VolumeKind::Independent;
    side.parent = 0;
    side.attach = scene::Vec3{0, 1, 0};
    t.volumes.push_back(side);
    apply(doc, scene::AddTree{t});
    scene::Species s = deriveAndCheck(doc, 3, 2, "left out 1 volumes off the stacked chain");
    ASSERT_EQ(s.volumes.size(), 2u);
    EXPECT_DOUBLE_EQ(s.volumes[0].params.gravitropism.min, 0.2);
    EXPECT_DOUBLE_EQ(s.volumes[0].params.gravitropism.max, 0.3);
    EXPECT_NEAR(s.volumes[0].bottomWidth.min, 2.4, 1e-6);
    EXPECT_NEAR(s.volumes[0].bottomWidth.max, 3.6, 1e-6);
    EXPECT_EQ(s.bark, scene::Bark{});
}

TEST(DeriveSpecies, FromATreeDrawnAsLines)
{
    scene::Scene doc = loadFile("scenes/paper/fig3_two_line.json");
    ASSERT_FALSE(doc.trees.empty());
    ASSERT_TRUE(std::holds_alternative<scene::Lines>(doc.trees[0].volumes[0].shape));
    deriveAndCheck(doc, doc.trees[0].id, 2, "");
}

TEST_F(DefaultForest, FromAScatteredTreeWithItsSpeciesBark)
{
    scene::Scene doc = forest();
    scene::ExpandResult one = scene::expandTree(doc, 100);
    ASSERT_EQ(one.trees.size(), 1u);
    scene::Species s = deriveAndCheck(doc, 100, one.trees[0].spec.volumes.size(), "");
    EXPECT_EQ(s.bark, speciesNamed(doc, one.trees[0].species).bark);
    EXPECT_FALSE(s.preset);
    // With no spread a one-level species regrows the tree's volume itself (it stands upright).
    scene::Scene upright = doc;
    scene::Tree t;
    t.id = 5;
    scene::Volume v;
    v.shape = scene::Frustum{{0, 0, 0}, {0, 5, 0}, 3, 2};
    t.volumes = {v};
    apply(upright, scene::AddTree{t});
    apply(upright, scene::DeriveSpecies{.tree = 5, .name = "exact", .spread = 0});
    scene::Tree copy;
    copy.id = 6;
    copy.species = "exact";
    apply(upright, scene::AddTree{copy});
    scene::UniqueTreeResult grown = scene::uniqueTree(upright, 6);
    ASSERT_TRUE(grown.tree);
    ASSERT_EQ(grown.tree->volumes.size(), 1u);
    EXPECT_EQ(std::get<scene::Frustum>(grown.tree->volumes[0].shape), (scene::Frustum{{0, 0, 0}, {0, 5, 0}, 3, 2}));
}

// ---- saving a species as a preset ----

std::string fileText(const std::filesystem::path& p)
{
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST_F(DefaultForest, ASpeciesSavedAsAPresetLoadsBack)
{
    PresetDir dir;
    scene::Scene doc = forest();
    apply(doc, widerBroadleaf(doc));
    apply(doc, scene::RenameSpecies{"broadleaf", "wideOak"});
    const scene::Species& oak = speciesNamed(doc, "wideOak");
    ASSERT_TRUE(oak.seedName);
    const std::filesystem::path file = dir / "species/wide_oak.json";
    scene::PresetSaveResult saved = scene::saveSpeciesPreset(oak, file);
    ASSERT_TRUE(saved.ok) << saved.error;
    scene::SpeciesLoadResult back = scene::loadSpeciesFile(file);
    ASSERT_TRUE(back.species) << scene::formatError(back.errors[0]);
    scene::Species recipe = oak;
    recipe.seedName.reset(); // a fresh recipe elsewhere
    EXPECT_EQ(*back.species, recipe);
    EXPECT_EQ(fileText(file), scene::speciesPresetText(oak));

    // A failed write keeps the old bytes; a bad species or destination is refused before writing.
    const std::string before = fileText(file);
    scene::PresetSaveResult failed = scene::saveSpeciesPreset(speciesNamed(doc, "birch"), file, {.failAfterBytes = 10});
    EXPECT_FALSE(failed.ok);
    EXPECT_FALSE(failed.refused);
    EXPECT_EQ(fileText(file), before);
    scene::Species nan = oak;
    nan.volumes[0].height.min = std::numeric_limits<double>::quiet_NaN();
    scene::PresetSaveResult invalid = scene::saveSpeciesPreset(nan, file);
    EXPECT_TRUE(invalid.refused);
    EXPECT_NE(invalid.error.find("/species/volumes/0/height/0: must be in (0, 200], got nan"), std::string::npos)
        << invalid.error;
    EXPECT_EQ(fileText(file), before);
    scene::PresetSaveResult device = scene::saveSpeciesPreset(oak, "/dev/null");
    EXPECT_TRUE(device.refused);
    EXPECT_EQ(device.error, "cannot write /dev/null: not a regular file (a character device)");
    EXPECT_TRUE(scene::saveSpeciesPreset(oak, dir / "species").refused) << "a folder";
    EXPECT_TRUE(scene::saveSpeciesPreset(oak, dir / "none/x.json").refused);
}

// ---- scripts ----

TEST(SpeciesScript, EveryCommandReadsWritesAndReadsBackEqual)
{
    PresetDir dir;
    scene::Scene doc = loadFile("scenes/forest.json");
    doc.scatter[0].count = 20;
    const std::string text = R"({"format": "sylva-script", "version": 1, "commands": [
      {"op": "setSpecies", "species": {"name": "poplar", "stackCount": [1, 2], "volumes": [
        {"height": [3, 4], "bottomWidth": 2, "topWidth": [1, 1.5], "tilt": [0, 5], "gravitropism": [-0.1, 0.2]},
        {"height": 2, "bottomWidth": 1.5, "topWidth": 0.5, "leaves": {"perBranch": 5}}], "bark": {"color": [0.5, 0.5, 0.4]}}},
      {"op": "addSpecies", "species": {"name": "shrub", "variants": 3, "volumes": [{"height": 1, "bottomWidth": 1, "topWidth": 1}]}},
      {"op": "addTree", "tree": {"id": 60, "position": [1, 1], "species": "shrub"}},
      {"op": "renameSpecies", "name": "shrub", "to": "bush"},
      {"op": "deleteTree", "tree": 60},
      {"op": "deleteSpecies", "name": "bush"},
      {"op": "undo"},
      {"op": "deriveSpecies", "tree": 1, "name": "myOak", "spread": 0.25},
      {"op": "deriveSpecies", "tree": 100, "name": "myBirch"},
      {"op": "addTree", "tree": {"id": 61, "position": [2, 2], "species": "myOak"}},
      {"op": "addSpecies", "preset": "species/birch.json"}]})";
    doc.species.erase(doc.species.begin() + 2); // birch comes back from its preset at the end
    doc.trees.pop_back();
    doc.scatter[0].species.erase(doc.scatter[0].species.begin());
    scene::ScriptLoadResult loaded = scene::parseScript(text, (dir / "s.json").string(), doc);
    ASSERT_TRUE(loaded.script) << scene::formatError(loaded.errors[0]);
    const scene::Script& script = *loaded.script;
    ASSERT_EQ(script.steps.size(), 11u);
    EXPECT_EQ(std::get<scene::DeriveSpecies>(script.steps[8].command).spread, 0.15) << "the default spread";
    scene::ScriptLoadResult again = scene::parseScript(scene::serializeScript(script), (dir / "s.json").string(), doc);
    ASSERT_TRUE(again.script) << scene::formatError(again.errors[0]);
    EXPECT_EQ(*again.script, script);

    scene::EditHistory history;
    for (const scene::ScriptStep& step : script.steps) {
        scene::ApplyOptions where{.file = "s.json", .pointer = step.pointer};
        bool ok = step.kind == scene::ScriptStep::Kind::Apply ? history.apply(doc, step.command, where).ok
                                                              : history.undo(doc, where).ok;
        ASSERT_TRUE(ok) << step.pointer;
    }
    EXPECT_TRUE(scene::findSpecies(doc, "bush"));
    EXPECT_EQ(speciesNamed(doc, "bush").seedName, "shrub");
    EXPECT_TRUE(scene::findSpecies(doc, "myOak"));
    EXPECT_EQ(speciesNamed(doc, "birch").preset, "species/birch.json");
    ASSERT_TRUE(scene::saveScene(doc, dir / "scripted.json").ok);
    scene::LoadResult back = scene::loadScene(dir / "scripted.json");
    ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.scene, doc);
}

TEST(SpeciesScript, ErrorsNameTheFileAndPointer)
{
    const scene::Scene ctx = loadFile("scenes/forest.json");
    auto first = [&](const std::string& commands) {
        std::string text = R"({"format": "sylva-script", "version": 1, "commands": )" + commands + "}";
        std::vector<scene::LoadError> e = scene::parseScript(text, "s.json", ctx).errors;
        return e.empty() ? std::string("no error") : scene::formatError(e[0]);
    };
    EXPECT_EQ(first(R"([{"op": "addSpecies"}])"),
              "s.json: /commands/0: give either \"species\" (a species object) or \"preset\" (a species preset file)");
    EXPECT_EQ(first(R"([{"op": "setSpecies", "species": {"name": "birch", "volumes": [{"height": 0, "bottomWidth": 1, "topWidth": 1}]}}])"),
              "s.json: /commands/0/species/volumes/0/height: must be in (0, 200], got 0");
    EXPECT_EQ(first(R"([{"op": "setSpecies", "name": "birch", "species": {}}])"),
              "s.json: /commands/0/name: unknown key \"name\"");
    EXPECT_EQ(first(R"([{"op": "renameSpecies", "name": "birch", "to": "white birch"}])"),
              "s.json: /commands/0/to: species names are 1-64 characters of A-Z a-z 0-9 _ -, got \"white birch\"");
    EXPECT_EQ(first(R"([{"op": "deleteSpecies"}])"), "s.json: /commands/0/name: required");
    EXPECT_EQ(first(R"([{"op": "deriveSpecies", "tree": 1, "name": "x", "spread": 2}])"),
              "s.json: /commands/0/spread: must be in [0, 0.9], got 2");
    EXPECT_EQ(first(R"([{"op": "addTree", "tree": {"id": 50, "position": [0, 0], "species": "oak"}}])"),
              "s.json: /commands/0/tree/species: unknown species \"oak\"");
    EXPECT_EQ(first(R"([{"op": "renameSpecies", "name": "birch", "to": "oak"},
                        {"op": "addTree", "tree": {"id": 50, "position": [0, 0], "species": "oak"}}])"),
              "no error") << "a name a script gives is one its later trees may use";
}

} // namespace
