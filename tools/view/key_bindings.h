// Every key and pointer binding of the window, in one table: the window dispatches key presses
// through it, `sylva view --help` prints it, and the help overlay (F1 or ?) draws it, so the three
// can never disagree.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace sylva {

class ViewApp;

enum class Trigger : uint8_t {
    Press,   // once when the key goes down
    Hold,    // every frame while the key is held
    Pointer, // a mouse gesture, listed for the help only (the active tool handles it)
};

struct KeyBinding {
    Trigger trigger;
    int key;               // GLFW key code; 0 for pointer rows
    uint8_t modifiers;     // Modifier flags that must be held, exactly (view/interaction_tool.h)
    const char* keys;      // as the help shows it, e.g. "Ctrl+Z"
    const char* action;    // what it does
    void (*run)(ViewApp&); // nullptr for pointer rows
};

std::span<const KeyBinding> keyBindings();

// The table as plain text, two columns, for `sylva view --help`.
std::string keyBindingsText();

// The help overlay; `open` false closes it.
void drawKeyHelp(bool* open);

} // namespace sylva
