#include "growth_param_json.h"
#include "growth_param_table.h"
#include "load_parts.h"
#include "paint_json.h"

namespace scene::detail {

bool validSpeciesName(const std::string& s)
{
    if (s.empty() || s.size() > 64)
        return false;
    for (char c : s) {
        bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
        if (!ok)
            return false;
    }
    return true;
}

namespace {

bool readTemplate(Reader& r, const Json& j, const std::string& ptr, int budget, VolumeTemplate& t)
{
    if (!r.object(j, ptr, {"height", "bottomWidth", "topWidth", "tilt"}, growthKeys()))
        return false;
    auto rangeField = [&](const char* name, bool required, Bounds b, Range& out) {
        r.field(j, ptr, name, required, [&](const Json& v, const std::string& p) { return r.range(v, p, b, out); });
    };
    rangeField("height", true, {0, 200, true}, t.height);
    rangeField("bottomWidth", true, kWidth, t.bottomWidth);
    rangeField("topWidth", true, kWidth, t.topWidth);
    rangeField("tilt", false, {0, 60}, t.tilt);
    readGrowthParams(r, j, ptr, {.ranges = true, .budget = budget}, t.params);
    return true;
}


} // namespace

bool readSpeciesBody(Reader& r, const Json& j, const std::string& ptr, int budget, Species& s)
{
    if (!r.object(j, ptr, {"name", "seedName", "variants", "stackCount", "volumes", "bark", "placement", "age", "look"}))
        return false;
    auto name = [&](const Json& v, const std::string& p, std::string& out) {
        if (!r.string(v, p, out))
            return false;
        if (!validSpeciesName(out)) {
            r.error(p, "species names are 1-64 characters of A-Z a-z 0-9 _ -, got \"" + out + "\"");
            return false;
        }
        return true;
    };
    r.field(j, ptr, "name", true, [&](const Json& v, const std::string& p) { return name(v, p, s.name); });
    r.optional(j, ptr, "seedName", s.seedName, name);
    r.field(j, ptr, "variants", false, [&](const Json& v, const std::string& p) { return r.integer(v, p, 0, 4096, s.variants); });
    bool stackOk = r.field(j, ptr, "stackCount", false,
                           [&](const Json& v, const std::string& p) { return r.intRange(v, p, 1, 16, s.stackCount); });
    bool volumesOk = r.field(j, ptr, "volumes", true, [&](const Json& v, const std::string& p) {
        if (!r.array(v, p, "a species", kMaxTemplates, "volume templates"))
            return false;
        bool ok = true;
        s.volumes.resize(v.size());
        for (size_t i = 0; i < v.size(); ++i)
            ok = readTemplate(r, v[i], idx(p, i), budget, s.volumes[i]) && ok;
        return ok;
    });
    if (stackOk && volumesOk && size_t(s.stackCount.max) > s.volumes.size())
        r.error(key(ptr, "stackCount"), "max " + std::to_string(s.stackCount.max) + " exceeds the " +
                                            std::to_string(s.volumes.size()) + " volume templates");
    r.field(j, ptr, "bark", false, [&](const Json& v, const std::string& p) {
        if (!r.object(v, p, {"color"}))
            return false;
        r.field(v, p, "color", false, [&](const Json& x, const std::string& q) { return r.vec(x, q, kUnit, s.bark.color); });
        return true;
    });
    r.optional(j, ptr, "placement", s.placement, [&](const Json& v, const std::string& p, Placement& x) { return readPlacement(r, v, p, x); });
    r.optional(j, ptr, "age", s.age, [&](const Json& v, const std::string& p, Range& x) { return r.range(v, p, kAge, x); });
    r.optional(j, ptr, "look", s.look, [&](const Json& v, const std::string& p, SpeciesLook& x) {
        std::string lookName;
        if (!r.string(v, p, lookName))
            return false;
        std::optional<SpeciesLook> look = speciesLookFromName(lookName);
        if (!look)
            r.error(p, "expected \"broadleaf\", \"birch\", \"conifer\" or \"poplar\", got \"" + lookName.substr(0, 64) + "\"");
        x = look.value_or(SpeciesLook::Broadleaf);
        return look.has_value();
    });
    return true;
}


SpeciesLoadResult speciesFromRoot(const Json& root, const std::string& fileName, std::vector<LoadError> errors)
{
    SpeciesLoadResult result;
    Reader r(fileName, errors);
    Species s;
    try {
        if (readHeader(r, root, "sylva-species")) {
            r.object(root, "", {"format", "version", "species"});
            r.field(root, "", "species", true,
                    [&](const Json& v, const std::string& p) { return readSpeciesBody(r, v, p, kMaxBudget, s); });
        }
    } catch (const TooManyErrors&) { // the errors so far are the result
    }
    if (errors.empty())
        result.species = std::move(s);
    result.errors = std::move(errors);
    return result;
}

} // namespace scene::detail
