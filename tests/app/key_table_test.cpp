// The window's key table is the one source of the bindings: no two rows fire on the same key and
// modifiers, every row is described, and the --help text lists every row.
#include "view/key_bindings.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

namespace {

using sylva::KeyBinding;
using sylva::Trigger;

TEST(KeyTable, NoTwoBindingsShareAKeyAndModifiers)
{
    std::set<std::pair<int, int>> seen;
    for (const KeyBinding& b : sylva::keyBindings()) {
        if (b.trigger == Trigger::Pointer)
            continue;
        EXPECT_TRUE(seen.insert({b.key, b.modifiers}).second) << b.keys << " is bound twice";
    }
}

TEST(KeyTable, EveryRowIsDescribedAndKeysHaveActions)
{
    for (const KeyBinding& b : sylva::keyBindings()) {
        EXPECT_NE(std::string(b.keys), "");
        EXPECT_NE(std::string(b.action), "") << b.keys;
        if (b.trigger == Trigger::Pointer) {
            EXPECT_EQ(b.key, 0) << b.keys;
            EXPECT_EQ(b.run, nullptr) << b.keys;
        } else {
            EXPECT_GT(b.key, 0) << b.keys;
            EXPECT_NE(b.run, nullptr) << b.keys;
        }
    }
}

TEST(KeyTable, HelpTextListsEveryBinding)
{
    const std::string text = sylva::keyBindingsText();
    for (const KeyBinding& b : sylva::keyBindings()) {
        EXPECT_NE(text.find(b.keys), std::string::npos) << b.keys << " missing from the help";
        // The description's first word starts the row's text (the rest may wrap).
        std::string first = std::string(b.action).substr(0, std::string(b.action).find(' '));
        EXPECT_NE(text.find(first), std::string::npos) << b.action;
    }
    for (size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1) {
        EXPECT_LE(end - at, 104u) << "a help line is too long";
        EXPECT_NE(text[end - 1], ' ') << "a help line ends in a space";
    }
}

TEST(KeyTable, TheWindowsEssentialKeysAreBound)
{
    auto bound = [](const char* keys) {
        for (const KeyBinding& b : sylva::keyBindings())
            if (std::string(b.keys) == keys)
                return true;
        return false;
    };
    for (const char* keys : {"W", "A", "S", "D", "Q", "E", "V", "B", "Ctrl+Z", "Ctrl+Y", "Ctrl+S", "F1", "?", "Esc"})
        EXPECT_TRUE(bound(keys)) << keys;
}

} // namespace
