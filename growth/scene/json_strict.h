// Private to sylva_scene (it pulls in nlohmann-json, which is slow to compile): a strict JSON reader.
//
// nlohmann's own DOM parser silently keeps the last of duplicate keys and recurses without bound, so
// the DOM is built here through its SAX interface: duplicate keys are errors (the first value is
// kept), nesting deeper than kMaxDepth stops the parse, non-finite numbers are rejected, and syntax
// errors name the byte offset and the JSON pointer reached so far.
#pragma once

#include "bounded_read.h"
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

// The most memory the values of one document may take, as the parser tallies it (json_strict.cpp:
// 32 bytes a value, 64 more for a string, array or object, 96 more an object key, and the bytes of
// strings and keys; within a few percent of what the values really take, or above it). A file under
// its size cap (bounded_read.h) that would need more is refused while it is read, so no input takes
// more than this (plus its own text) to parse. A saved 7,936-branch sketch of 7.4 MB tallies 27 MB; a
// 128 MiB file of empty objects stops at 1536 MiB (1.5 GB resident at most).
constexpr size_t kMaxDomBytes = size_t(1536) << 20;

struct StrictParse {
    std::optional<Json> root;      // unset after a syntax error; set (possibly with errors) otherwise
    std::vector<LoadError> errors; // syntax, depth, size and duplicate-key errors

    StrictParse() = default;
    StrictParse(StrictParse&&) = default;
    StrictParse& operator=(StrictParse&&) = default;
    ~StrictParse(); // releases root without allocating (releaseDom)
};

// Empties `j` depth first without allocating. nlohmann's destructor first moves a container's
// children into a new vector, which throws inside a noexcept destructor (and aborts) when memory has
// run out, as it has after a bad_alloc while parsing. Needs j nested at most kMaxDepth deep.
void releaseDom(Json& j) noexcept;

StrictParse parseStrict(std::string_view text, const std::string& fileName);

// RFC 6901 escaping of one reference token: '~' becomes "~0", '/' becomes "~1".
std::string escapePointer(std::string_view token);

// Reads the file at `path` through the bounded reader (bounded_read.h) with `kind`'s cap and gives its
// text to parse(text, fileName); a file that cannot be read gives a Result holding only that error.
template <class Result, class Parse>
Result parseFile(const std::filesystem::path& path, InputKind kind, Parse&& parse)
{
    InputRead read = readInput(path, kind);
    if (!read.bytes) {
        Result r;
        r.errors.push_back({path.string(), "", read.error});
        return r;
    }
    return parse(*read.bytes, path.string());
}

} // namespace scene::detail
