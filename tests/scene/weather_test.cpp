// The scene's "wind" and "sky" (scenes/README.md): saved and loaded back exactly, refused with their
// pointer and bound when out of range, and set and undone by the setWind and setSky commands.
#include "growth/scene/command_json.h"
#include "growth/scene/edit_command.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <gtest/gtest.h>

#include <string>

namespace {

std::string sceneWith(const std::string& fields)
{
    return R"({"format": "sylva-scene", "version": 1, "seed": 3)" + fields + "}";
}

scene::Scene load(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "weather.json");
    EXPECT_TRUE(r.errors.empty()) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.scene.value_or(scene::Scene{});
}

// The first error's pointer and reason, "" when it loads.
std::string firstError(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "weather.json");
    return r.errors.empty() ? "" : r.errors[0].pointer + ": " + r.errors[0].reason;
}

TEST(Weather, MissingMeansNone)
{
    scene::Scene s = load(sceneWith(""));
    EXPECT_FALSE(s.wind);
    EXPECT_FALSE(s.sky);
    EXPECT_EQ(scene::serializeScene(s).find("wind"), std::string::npos);
    EXPECT_EQ(scene::serializeScene(s).find("sky"), std::string::npos);
}

TEST(Weather, FieldsAreReadAndKeptThroughSaveAndLoad)
{
    scene::Scene s = load(sceneWith(R"(, "wind": {"strength": 1.25, "direction": 300.5, "gusts": 0.1,
        "gustSpeed": 12.5, "gustLength": 75}, "sky": {"timeOfDay": 17.75, "latitude": -33.9, "dayOfYear": 355,
        "turbidity": 6.5})"));
    ASSERT_TRUE(s.wind && s.sky);
    EXPECT_EQ(*s.wind, (scene::Wind{1.25, 300.5, 0.1, 12.5, 75}));
    EXPECT_EQ(*s.sky, (scene::Sky{17.75, -33.9, 355, 6.5}));
    scene::Scene back = load(scene::serializeScene(s));
    EXPECT_EQ(back, s);
    EXPECT_EQ(scene::serializeScene(back), scene::serializeScene(s));
}

TEST(Weather, EmptyObjectsTakeTheDefaultsAndStayPresent)
{
    scene::Scene s = load(sceneWith(R"(, "wind": {"strength": 0}, "sky": {})"));
    ASSERT_TRUE(s.wind && s.sky);
    EXPECT_EQ(s.wind->strength, 0);
    EXPECT_EQ(s.wind->gustSpeed, scene::Wind{}.gustSpeed);
    EXPECT_EQ(*s.sky, scene::Sky{});
    EXPECT_EQ(load(scene::serializeScene(s)), s);
}

TEST(Weather, OutOfRangeAndUnknownKeysAreRefusedWithTheirPointer)
{
    EXPECT_EQ(firstError(sceneWith(R"(, "wind": {"strength": 3.5})")), "/wind/strength: must be in [0, 3], got 3.5");
    EXPECT_EQ(firstError(sceneWith(R"(, "wind": {"direction": 360})")), "/wind/direction: must be in [0, 360), got 360");
    EXPECT_EQ(firstError(sceneWith(R"(, "wind": {"gustSpeed": 0})")), "/wind/gustSpeed: must be in (0, 50], got 0");
    EXPECT_EQ(firstError(sceneWith(R"(, "wind": {"gustLength": 0.5})")), "/wind/gustLength: must be in [1, 1000], got 0.5");
    EXPECT_EQ(firstError(sceneWith(R"(, "sky": {"timeOfDay": 25})")), "/sky/timeOfDay: must be in [0, 24], got 25");
    EXPECT_EQ(firstError(sceneWith(R"(, "sky": {"latitude": -91})")), "/sky/latitude: must be in [-90, 90], got -91");
    EXPECT_EQ(firstError(sceneWith(R"(, "sky": {"turbidity": 1})")), "/sky/turbidity: must be in [1.7, 10], got 1");
    EXPECT_EQ(firstError(sceneWith(R"(, "sky": {"dayOfYear": 0})")), "/sky/dayOfYear: must be in [1, 366], got 0");
    EXPECT_NE(firstError(sceneWith(R"(, "sky": {"time": 12})")).find("/sky/time: unknown key"), std::string::npos);
    EXPECT_NE(firstError(sceneWith(R"(, "wind": 2)")).find("/wind: expected an object"), std::string::npos);
    EXPECT_NE(firstError(sceneWith(R"(, "wind": {"strength": "strong"})")).find("/wind/strength: expected a number"),
              std::string::npos);
}

TEST(Weather, CommandsSetAndUndo)
{
    scene::Scene s = load(sceneWith(""));
    const scene::Scene before = s;
    scene::ApplyResult wind = scene::applyCommand(s, scene::SetWind{scene::Wind{2, 90, 0.5, 6, 40}});
    ASSERT_TRUE(wind.ok) << wind.error.reason;
    EXPECT_TRUE(wind.wholeScene);
    scene::ApplyResult sky = scene::applyCommand(s, scene::SetSky{scene::Sky{7, 50, 100, 3}});
    ASSERT_TRUE(sky.ok) << sky.error.reason;
    EXPECT_EQ(s.wind->strength, 2);
    EXPECT_EQ(s.sky->timeOfDay, 7);
    scene::revert(s, sky.revert);
    scene::revert(s, wind.revert);
    EXPECT_EQ(s, before);
}

TEST(Weather, CommandsRefuseWhatTheLoaderRefusesAndChangeNothing)
{
    scene::Scene s = load(sceneWith(R"(, "sky": {"timeOfDay": 9})"));
    const scene::Scene before = s;
    scene::ApplyResult r = scene::applyCommand(s, scene::SetSky{scene::Sky{30, 45, 172, 3}});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.reason.find("must be in [0, 24]"), std::string::npos) << r.error.reason;
    EXPECT_NE(r.error.pointer.find("/sky/timeOfDay"), std::string::npos) << r.error.pointer;
    scene::ApplyResult w = scene::applyCommand(s, scene::SetWind{scene::Wind{-1, 0, 0.5, 6, 40}});
    EXPECT_FALSE(w.ok);
    EXPECT_EQ(s, before);
}

TEST(Weather, ScriptCommandsRoundTrip)
{
    const std::string text = R"({"format": "sylva-script", "version": 1, "commands": [
        {"op": "setWind", "wind": {"strength": 0.5, "direction": 45}},
        {"op": "setSky", "sky": {"timeOfDay": 18}},
        {"op": "setWind", "wind": null}]})";
    scene::ScriptLoadResult r = scene::parseScript(text, "s.json", scene::Scene{});
    ASSERT_TRUE(r.script) << scene::formatError(r.errors[0]);
    ASSERT_EQ(r.script->steps.size(), 3u);
    EXPECT_EQ(std::get<scene::SetWind>(r.script->steps[0].command).wind->direction, 45);
    EXPECT_EQ(std::get<scene::SetSky>(r.script->steps[1].command).sky->timeOfDay, 18);
    EXPECT_FALSE(std::get<scene::SetWind>(r.script->steps[2].command).wind);
    scene::ScriptLoadResult back = scene::parseScript(scene::serializeScript(*r.script), "s.json", scene::Scene{});
    ASSERT_TRUE(back.script);
    EXPECT_EQ(*back.script, *r.script);
    scene::ScriptLoadResult bad = scene::parseScript(
        R"({"format": "sylva-script", "version": 1, "commands": [{"op": "setSky", "sky": {"latitude": 100}}]})", "s.json",
        scene::Scene{});
    ASSERT_FALSE(bad.errors.empty());
    EXPECT_EQ(bad.errors[0].pointer, "/commands/0/sky/latitude");
}

} // namespace
