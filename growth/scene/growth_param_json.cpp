#include "growth_param_json.h"

#include "growth_param_table.h"
#include "overloaded.h"

#include <span>

namespace scene::detail {
namespace {

bool readRow(Reader& r, const Json& v, const std::string& p, const GrowthParam& row, const ParamReading& how,
             GrowthParams& g)
{
    const Bounds& b = row.bounds;
    const int lo = int(b.lo), hi = int(b.hi);
    return std::visit(Overloaded{
                          [&](double* x) { return r.number(v, p, b, *x); },
                          [&](int* x) { return r.integer(v, p, lo, hi, *x); },
                          [&](Vec3* x) { return r.vec(v, p, b, *x); },
                          [&](IntRange* x) {
                              if (!r.intRange(v, p, lo, hi, *x))
                                  return false;
                              if (row.withinBudget && x->max > how.budget)
                                  r.error(p, std::string(row.key) + " max " + std::to_string(x->max) +
                                                 " exceeds the branch budget " + std::to_string(how.budget));
                              return true;
                          },
                          [&](Range* x) {
                              if (how.ranges)
                                  return r.range(v, p, b, *x);
                              double one = 0;
                              if (!r.number(v, p, b, one))
                                  return false;
                              *x = {one, one};
                              return true;
                          },
                      },
                      row.member(g));
}

// The rows from `first` that share its group.
std::span<const GrowthParam> groupAt(std::span<const GrowthParam> rows, size_t first)
{
    size_t end = first + 1;
    while (!rows[first].group.empty() && end < rows.size() && rows[end].group == rows[first].group)
        ++end;
    return rows.subspan(first, end - first);
}

OrderedJson valueJson(const GrowthParam& row, const GrowthParams& g, bool ranges)
{
    return std::visit(Overloaded{
                          [](const double* x) { return OrderedJson(*x); },
                          [](const int* x) { return OrderedJson(*x); },
                          [](const Vec3* x) { return vecJson(*x); },
                          [](const IntRange* x) { return minMaxJson(*x); },
                          [&](const Range* x) { return ranges ? minMaxJson(*x) : OrderedJson(x->min); },
                      },
                      row.get(g));
}

} // namespace

void readGrowthParams(Reader& r, const Json& obj, const std::string& ptr, const ParamReading& how, GrowthParams& g)
{
    const std::span<const GrowthParam> rows = growthParams();
    for (size_t i = 0; i < rows.size();) {
        const std::span<const GrowthParam> group = groupAt(rows, i);
        i += group.size();
        const GrowthParam& first = group.front();
        if (first.group.empty()) {
            r.field(obj, ptr, first.key, false,
                    [&](const Json& v, const std::string& p) { return readRow(r, v, p, first, how, g); });
            continue;
        }
        r.field(obj, ptr, first.group, false, [&](const Json& v, const std::string& p) {
            if (!r.object(v, p, {}, growthGroupKeys(first.group)))
                return false;
            for (const GrowthParam& row : group)
                r.field(v, p, row.key, false,
                        [&](const Json& x, const std::string& q) { return readRow(r, x, q, row, how, g); });
            return true;
        });
    }
}

uint32_t paramsPresent(const Json& obj)
{
    uint32_t bits = 0;
    for (const GrowthParam& row : growthParams()) {
        const Json* holder = &obj;
        if (!row.group.empty()) {
            auto it = obj.find(std::string(row.group));
            holder = it != obj.end() && it->is_object() ? &*it : nullptr;
        }
        if (holder && holder->contains(std::string(row.key)))
            bits |= row.bit();
    }
    return bits;
}

uint32_t paramsDiffering(const GrowthParams& a, const GrowthParams& b)
{
    uint32_t bits = 0;
    for (const GrowthParam& row : growthParams())
        if (!row.same(a, b))
            bits |= row.bit();
    return bits;
}

void writeGrowthParams(OrderedJson& o, const GrowthParams& g, uint32_t bits, bool ranges)
{
    for (const GrowthParam& row : growthParams()) {
        if (!(bits & row.bit()))
            continue;
        OrderedJson& holder = row.group.empty() ? o : o[std::string(row.group)];
        holder[std::string(row.key)] = valueJson(row, g, ranges);
    }
}

} // namespace scene::detail
