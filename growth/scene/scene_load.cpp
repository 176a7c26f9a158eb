#include "scene_load.h"
#include "load_failure.h"

#include "load_parts.h"

#include <new>
#include <stdexcept>

namespace scene {

namespace detail {

// Checks "format" and "version" of a file; false (after reporting) when the rest cannot be read.
bool readExcludeIds(Reader& r, const Json& v, const std::string& p,
                    const std::function<std::string(uint32_t)>& outOfRange, std::vector<uint32_t>& out)
{
    if (!v.is_array()) {
        r.wrongType(v, p, "an array of tree ids");
        return false;
    }
    for (size_t i = 0; i < v.size(); ++i) {
        uint32_t id = 0;
        if (!r.u32(v[i], idx(p, i), id))
            continue;
        if (std::string why = outOfRange(id); !why.empty()) {
            r.error(idx(p, i), why);
            continue;
        }
        if (!out.empty() && id <= out.back()) {
            r.error(idx(p, i), "ids must be listed in increasing order without repeats, got " + std::to_string(id) +
                                   " after " + std::to_string(out.back()));
            continue;
        }
        out.push_back(id);
    }
    return true;
}

bool readHeader(Reader& r, const Json& root, std::string_view format, int newest, int* version)
{
    if (!root.is_object()) {
        r.error("", std::string("expected a JSON object at the top level, got ") + root.type_name());
        return false;
    }
    bool ok = r.field(root, "", "format", true, [&](const Json& v, const std::string& p) {
        std::string f;
        if (!r.string(v, p, f))
            return false;
        if (f != format) {
            r.error(p, "expected \"" + std::string(format) + "\", got \"" + f + "\"");
            return false;
        }
        return true;
    });
    if (!ok)
        return false;
    return r.field(root, "", "version", true, [&](const Json& v, const std::string& p) {
        if (!v.is_number_integer()) {
            r.wrongType(v, p, "an integer");
            return false;
        }
        if (!v.is_number_unsigned() || v.get<uint64_t>() < 1 || v.get<uint64_t>() > uint64_t(newest)) {
            std::string n = v.is_number_unsigned() ? std::to_string(v.get<uint64_t>()) : std::to_string(v.get<int64_t>());
            std::string reads = newest == 1 ? "1" : "1 to " + std::to_string(newest);
            r.error(p, "unsupported version " + n + " (this Sylva reads " + reads + ")");
            return false;
        }
        if (version)
            *version = int(v.get<uint64_t>());
        return true;
    });
}


} // namespace detail

namespace {

template <class Result, class FromRoot>
Result parseWith(std::string_view text, const std::string& fileName, FromRoot fromRoot)
{
    try {
        detail::StrictParse parsed = detail::parseStrict(text, fileName);
        if (!parsed.root) {
            Result r;
            r.errors = std::move(parsed.errors);
            return r;
        }
        return fromRoot(*parsed.root, fileName, std::move(parsed.errors));
    } catch (const std::exception& e) { // the readers catch TooManyErrors themselves
        Result r;
        detail::addLoadFailure(r.errors, fileName, e);
        return r;
    }
}

} // namespace

LoadResult parseScene(std::string_view text, std::string fileName)
{
    return parseWith<LoadResult>(text, fileName, detail::sceneFromRoot);
}

LoadResult loadScene(const std::filesystem::path& path)
{
    return detail::parseFile<LoadResult>(path, InputKind::Scene, parseScene);
}

SpeciesLoadResult parseSpeciesFile(std::string_view text, std::string fileName)
{
    return parseWith<SpeciesLoadResult>(text, fileName, detail::speciesFromRoot);
}

SpeciesLoadResult loadSpeciesFile(const std::filesystem::path& path)
{
    return detail::parseFile<SpeciesLoadResult>(path, InputKind::Preset, parseSpeciesFile);
}

} // namespace scene
