// Private to sylva_scene (it pulls in nlohmann-json, which is slow to compile): a strict JSON reader.
//
// nlohmann's own DOM parser silently keeps the last of duplicate keys and recurses without bound, so
// the DOM is built here through its SAX interface: duplicate keys are errors (the first value is
// kept), nesting deeper than kMaxDepth stops the parse, non-finite numbers are rejected, and syntax
// errors name the byte offset and the JSON pointer reached so far.
#pragma once

#include "load_error.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scene::detail {

using Json = nlohmann::json;

constexpr size_t kMaxDepth = 128;

struct StrictParse {
    std::optional<Json> root;      // unset after a syntax error; set (possibly with errors) otherwise
    std::vector<LoadError> errors; // syntax, depth and duplicate-key errors
};

StrictParse parseStrict(std::string_view text, const std::string& fileName);

// RFC 6901 escaping of one reference token: '~' becomes "~0", '/' becomes "~1".
std::string escapePointer(std::string_view token);

// Reads a whole file; on failure returns no text and sets `error` to "cannot open: <strerror>".
std::optional<std::string> readFile(const std::string& path, std::string& error);

// Reads the file at `path` and gives its text to parse(text, fileName); a file that cannot be read
// gives a Result holding only readFile()'s error.
template <class Result, class Parse>
Result parseFile(const std::filesystem::path& path, Parse&& parse)
{
    std::string error;
    std::optional<std::string> text = readFile(path.string(), error);
    if (!text) {
        Result r;
        r.errors.push_back({path.string(), "", error});
        return r;
    }
    return parse(*text, path.string());
}

} // namespace scene::detail
