// One problem found in a scene or species file, located by file and JSON pointer.
#pragma once

#include <string>

namespace scene {

struct LoadError {
    std::string file;    // the file as the caller named it (a preset: its path as resolved from the scene)
    std::string pointer; // RFC 6901 JSON pointer, e.g. "/trees/3/volumes/1/wb"; "" for the whole file
    std::string reason;  // one lower-case sentence, no trailing period

    bool operator==(const LoadError&) const = default;
};

// "file: pointer: reason", or "file: reason" when the pointer is empty (the whole file).
inline std::string formatError(const LoadError& e)
{
    std::string s = e.file;
    s += ": ";
    if (!e.pointer.empty()) {
        s += e.pointer;
        s += ": ";
    }
    s += e.reason;
    return s;
}

} // namespace scene
