// One problem found in a scene or species file, located by file and JSON pointer.
#pragma once

#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace scene {

struct LoadError {
    std::string file;    // the file as the caller named it (a preset: its path as resolved from the scene)
    std::string pointer; // RFC 6901 JSON pointer, e.g. "/trees/3/volumes/1/wb"; "" for the whole file
    std::string reason;  // one lower-case sentence, no trailing period

    bool operator==(const LoadError&) const = default;
};

// The most problems one load reports: a file of a million unknown keys must not take a gigabyte of
// messages, nor the time to find them all.
inline constexpr size_t kMaxErrors = 1000;

// Thrown by addError() past kMaxErrors, to stop reading; the loaders' entry points catch it and
// return the errors so far.
struct TooManyErrors : std::exception {
    const char* what() const noexcept override { return "too many problems"; }
};

// Appends `e`; past kMaxErrors, appends a last line saying the rest are left out and throws
// TooManyErrors (so error counts never stop growing while reading goes on).
inline void addError(std::vector<LoadError>& errors, LoadError e)
{
    if (errors.size() < kMaxErrors) {
        errors.push_back(std::move(e));
        return;
    }
    errors.push_back({std::move(e.file), "", "more problems follow; only the first " + std::to_string(kMaxErrors) +
                                                 " are listed"});
    throw TooManyErrors{};
}

inline void addErrors(std::vector<LoadError>& errors, const std::vector<LoadError>& more)
{
    for (const LoadError& e : more)
        addError(errors, e);
}

// `s` with its control characters (C0, DEL and the C1 range, U+0080 to U+009F) escaped as \n, \t,
// \u001b, ...: keys and values quoted from a file must not split an error line or drive the terminal.
inline std::string escapeControls(std::string_view s)
{
    std::string out;
    out.reserve(s.size());
    for (size_t i = 0; i < s.size(); ++i) {
        unsigned code = uint8_t(s[i]);
        const bool c1 = code == 0xc2 && i + 1 < s.size() && uint8_t(s[i + 1]) >= 0x80 && uint8_t(s[i + 1]) <= 0x9f;
        if (code >= 0x20 && code != 0x7f && !c1) {
            out += s[i];
            continue;
        }
        if (c1)
            code = uint8_t(s[++i]); // U+0080 to U+009F, two bytes in UTF-8
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", code);
        out += code == '\n' ? "\\n" : code == '\t' ? "\\t" : code == '\r' ? "\\r" : buf;
    }
    return out;
}

// "file: pointer: reason", or "file: reason" when the pointer is empty (the whole file); control
// characters escaped (escapeControls).
inline std::string formatError(const LoadError& e)
{
    std::string s = escapeControls(e.file);
    s += ": ";
    if (!e.pointer.empty()) {
        s += escapeControls(e.pointer);
        s += ": ";
    }
    s += escapeControls(e.reason);
    return s;
}

} // namespace scene
