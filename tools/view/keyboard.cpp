#include "view/keyboard.h"

#include "view/interaction_tool.h"
#include "view/key_bindings.h"

#include <GLFW/glfw3.h>

namespace sylva {

static_assert(GLFW_KEY_LAST + 1 == 349, "Keyboard::kKeyCount must cover every GLFW key");

void Keyboard::sample(GLFWwindow* window)
{
    bool seen[kKeyCount] = {}; // a key bound twice (S and Ctrl+S) is read once
    auto read = [&](int key) {
        if (seen[key])
            return;
        seen[key] = true;
        previous_[key] = down_[key];
        down_[key] = glfwGetKey(window, key) == GLFW_PRESS;
    };
    for (const KeyBinding& b : keyBindings())
        if (valid(b.key))
            read(b.key);
    for (int key : {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL, GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT,
                    GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT})
        read(key);
    modifiers_ = kNoModifier;
    if (down_[GLFW_KEY_LEFT_CONTROL] || down_[GLFW_KEY_RIGHT_CONTROL])
        modifiers_ |= kCtrl;
    if (down_[GLFW_KEY_LEFT_SHIFT] || down_[GLFW_KEY_RIGHT_SHIFT])
        modifiers_ |= kShift;
    if (down_[GLFW_KEY_LEFT_ALT] || down_[GLFW_KEY_RIGHT_ALT])
        modifiers_ |= kAlt;
    // A key that went down with a modifier (the S of Ctrl+S) stays part of that chord until released,
    // even when the modifier is let go first.
    for (int key = 0; key < kKeyCount; ++key)
        chord_[key] = down_[key] && (chord_[key] || (!previous_[key] && modifiers_ != kNoModifier));
}

} // namespace sylva
