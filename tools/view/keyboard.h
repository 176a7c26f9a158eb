// The keyboard, sampled once per frame: with GLFW's sticky keys a tap between two polls reads as
// pressed exactly once, so every key the window uses (the key table's and the modifiers) is read
// through here and nowhere else.
#pragma once

#include <cstdint>

struct GLFWwindow;

namespace sylva {

class Keyboard {
public:
    void sample(GLFWwindow* window);
    bool held(int key) const { return valid(key) && down_[key]; }
    bool pressed(int key) const { return valid(key) && down_[key] && !previous_[key]; }
    // Held since it went down with a modifier (a chord's key: not a key held alone to fly).
    bool chorded(int key) const { return valid(key) && chord_[key]; }
    // The Modifier flags held now.
    uint8_t modifiers() const { return modifiers_; }

private:
    static constexpr int kKeyCount = 349; // GLFW_KEY_LAST + 1
    static bool valid(int key) { return key > 0 && key < kKeyCount; }

    bool down_[kKeyCount] = {};
    bool previous_[kKeyCount] = {};
    bool chord_[kKeyCount] = {};
    uint8_t modifiers_ = 0;
};

} // namespace sylva
