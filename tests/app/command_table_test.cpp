// The command tables: names are unique, each entry can be found and is listed in the usage text.
#include "cli/command_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

void checkTable(std::span<const sylva::CommandEntry> table)
{
    std::set<std::string> names;
    const std::string list = sylva::commandList(table);
    for (const sylva::CommandEntry& c : table) {
        EXPECT_TRUE(names.insert(c.name).second) << c.name << " is listed twice";
        EXPECT_EQ(sylva::findCommand(table, c.name), &c) << c.name;
        EXPECT_NE(c.run, nullptr) << c.name;
        EXPECT_NE(list.find(std::string("  ") + c.name), std::string::npos) << c.name;
        EXPECT_NE(list.find(c.summary), std::string::npos) << c.name;
    }
    EXPECT_EQ(sylva::findCommand(table, "no-such-command"), nullptr);
}

TEST(CommandTable, CommandsAreUniqueAndListed)
{
    checkTable(sylva::commandTable());
    for (const char* name : {"validate", "view", "grow", "render", "export", "replay", "fit", "bench"})
        EXPECT_NE(sylva::findCommand(sylva::commandTable(), name), nullptr) << name;
}

TEST(CommandTable, BenchmarksAreUniqueAndListed)
{
    checkTable(sylva::benchTable());
    for (const char* name : {"grow", "forest", "edit", "render"})
        EXPECT_NE(sylva::findCommand(sylva::benchTable(), name), nullptr) << name;
}

} // namespace
