#include "sketch_json.h"

#include "growth/sketch/shape_ratio.h"
#include "growth/sketch/sketch_check.h"

namespace scene::detail {
namespace {

constexpr Bounds kPixel = {-1e6, 1e6};

bool boolean(Reader& r, const Json& v, const std::string& p, bool& out)
{
    if (!v.is_boolean()) {
        r.wrongType(v, p, "true or false");
        return false;
    }
    out = v.get<bool>();
    return true;
}

bool readPoints(Reader& r, const Json& j, const std::string& ptr, std::vector<glm::dvec3>& out)
{
    if (!j.is_array()) {
        r.wrongType(j, ptr, "an array of [x, y, z] points");
        return false;
    }
    if (j.size() < size_t(sketch::kMinSamples) || j.size() > size_t(sketch::kMaxSamples)) {
        r.error(ptr, "an outline has 2 to 256 points, got " + std::to_string(j.size()));
        return false;
    }
    out.resize(j.size());
    bool ok = true;
    for (size_t i = 0; i < j.size(); ++i) {
        Vec3 v{};
        ok = r.vec(j[i], idx(ptr, i), kLocal, v) && ok;
        out[i] = {v[0], v[1], v[2]};
    }
    return ok;
}

bool readOutline(Reader& r, const Json& j, const std::string& ptr, sketch::Outline& out)
{
    bool ok = r.field(j, ptr, "left", true, [&](const Json& v, const std::string& p) { return readPoints(r, v, p, out.left); });
    ok = r.field(j, ptr, "right", true, [&](const Json& v, const std::string& p) { return readPoints(r, v, p, out.right); }) && ok;
    if (ok && out.left.size() != out.right.size()) {
        r.error(key(ptr, "right"), "has " + std::to_string(out.right.size()) + " points, the left outline " +
                                      std::to_string(out.left.size()) + " (they are paired)");
        return false;
    }
    return ok;
}

bool readBranch(Reader& r, const Json& j, const std::string& ptr, sketch::SketchBranch& b)
{
    if (!r.object(j, ptr, {"id", "parent", "position", "kind", "left", "right", "drawn"}))
        return false;
    bool ok = r.field(j, ptr, "id", true, [&](const Json& v, const std::string& p) { return r.u32(v, p, b.id); });
    r.field(j, ptr, "parent", false, [&](const Json& v, const std::string& p) { return r.u32(v, p, b.parent); });
    r.optNumber(j, ptr, "position", kUnit, b.position);
    r.field(j, ptr, "kind", false, [&](const Json& v, const std::string& p) {
        std::string k;
        if (!r.string(v, p, k))
            return false;
        std::optional<sketch::BranchKind> kind = sketch::kindFromName(k);
        if (!kind) {
            r.error(p, "expected \"sketched\", \"predicted\" or \"picked\", got \"" + k + "\"");
            return false;
        }
        b.kind = *kind;
        return true;
    });
    sketch::BranchShape shape;
    ok = readOutline(r, j, ptr, shape.outline) && ok;
    r.field(j, ptr, "drawn", false, [&](const Json& v, const std::string& p) {
        if (!r.object(v, p, {"left", "right"}))
            return false;
        sketch::Outline drawn;
        if (!readOutline(r, v, p, drawn))
            return false;
        shape.drawn = std::move(drawn);
        return true;
    });
    b.shape = std::make_shared<const sketch::BranchShape>(std::move(shape));
    return ok;
}

void readPrediction(Reader& r, const Json& j, const std::string& ptr, sketch::Prediction& out)
{
    if (!r.object(j, ptr, {"branch", "shape", "fresh"}))
        return;
    r.field(j, ptr, "branch", true, [&](const Json& v, const std::string& p) { return r.u32(v, p, out.branch); });
    r.field(j, ptr, "shape", false, [&](const Json& v, const std::string& p) {
        std::string s;
        if (!r.string(v, p, s))
            return false;
        std::optional<sketch::CrownShape> shape = sketch::shapeFromName(s);
        if (!shape) {
            r.error(p, "unknown crown shape \"" + s + "\"");
            return false;
        }
        out.shape = *shape;
        return true;
    });
    r.field(j, ptr, "fresh", false, [&](const Json& v, const std::string& p) { return boolean(r, v, p, out.fresh); });
}

void readLeaves(Reader& r, const Json& j, const std::string& ptr, sketch::SketchLeaves& out)
{
    if (!r.object(j, ptr, {"color", "size", "perBranch", "blade"}))
        return;
    readLeafFields(r, j, ptr, false, out);
    r.field(j, ptr, "blade", false, [&](const Json& v, const std::string& p) {
        if (!v.is_array() || v.size() != size_t(sketch::kBladeStations)) {
            r.wrongType(v, p, "an array of 16 half-widths");
            return false;
        }
        std::vector<double> blade(v.size());
        bool ok = true, any = false;
        for (size_t i = 0; i < v.size(); ++i) {
            ok = r.number(v[i], idx(p, i), {0, sketch::kBladeMaxHalfWidth}, blade[i]) && ok;
            any = any || blade[i] > 0;
        }
        if (ok && !any) {
            r.error(p, "a blade must have some width (all half-widths are 0)");
            return false;
        }
        if (ok)
            out.blade = std::move(blade);
        return ok;
    });
}

} // namespace

bool readSketchCamera(Reader& r, const Json& j, const std::string& ptr, sketch::SketchCamera& out)
{
    if (!r.object(j, ptr, {"position", "target", "fovY", "width", "height"}))
        return false;
    Vec3 pos{}, target{};
    bool ok = r.field(j, ptr, "position", true, [&](const Json& v, const std::string& p) { return r.vec(v, p, kWorld, pos); });
    ok = r.field(j, ptr, "target", true, [&](const Json& v, const std::string& p) { return r.vec(v, p, kWorld, target); }) && ok;
    ok = r.field(j, ptr, "fovY", true, [&](const Json& v, const std::string& p) { return r.number(v, p, {1, 179, true, true}, out.fovY); }) && ok;
    ok = r.field(j, ptr, "width", true, [&](const Json& v, const std::string& p) { return r.integer(v, p, 16, 16384, out.width); }) && ok;
    ok = r.field(j, ptr, "height", true, [&](const Json& v, const std::string& p) { return r.integer(v, p, 16, 16384, out.height); }) && ok;
    out.position = {pos[0], pos[1], pos[2]};
    out.target = {target[0], target[1], target[2]};
    if (ok)
        if (sketch::SketchProblem problem = sketch::checkCamera(out); !problem.ok()) {
            r.error(ptr + problem.pointer, problem.reason);
            return false;
        }
    return ok;
}

bool readSpreadRule(Reader& r, const Json& j, const std::string& ptr, sketch::SpreadRule& out)
{
    std::string s;
    if (!r.string(j, ptr, s))
        return false;
    if (s != "bounded" && s != "thesis") {
        r.error(ptr, "expected \"bounded\" or \"thesis\", got \"" + s + "\"");
        return false;
    }
    out = s == "thesis" ? sketch::SpreadRule::Thesis : sketch::SpreadRule::Bounded;
    return true;
}

bool readLeafFields(Reader& r, const Json& j, const std::string& ptr, bool colorRequired, sketch::SketchLeaves& out)
{
    bool ok = r.field(j, ptr, "color", colorRequired, [&](const Json& v, const std::string& p) {
        Vec3 c{};
        if (!r.vec(v, p, kUnit, c))
            return false;
        out.color = {c[0], c[1], c[2]};
        return true;
    });
    ok = r.optNumber(j, ptr, "size", {0, 5, true}, out.size) && ok;
    return r.field(j, ptr, "perBranch", false,
                   [&](const Json& v, const std::string& p) { return r.integer(v, p, 0, 256, out.perBranch); }) && ok;
}

bool readStroke(Reader& r, const Json& j, const std::string& ptr, size_t least, std::vector<glm::dvec2>& out)
{
    if (!j.is_array()) {
        r.wrongType(j, ptr, "an array of [x, y] pixel positions");
        return false;
    }
    if (j.size() < least || j.size() > kMaxStrokePoints) {
        r.error(ptr, "a stroke has " + std::to_string(least) + " to " + std::to_string(kMaxStrokePoints) +
                         " points, got " + std::to_string(j.size()));
        return false;
    }
    out.resize(j.size());
    bool ok = true;
    for (size_t i = 0; i < j.size(); ++i) {
        Vec2 v{};
        ok = r.vec(j[i], idx(ptr, i), kPixel, v) && ok;
        out[i] = {v[0], v[1]};
    }
    return ok;
}

bool readSketch(Reader& r, const Json& j, const std::string& ptr, sketch::SketchTree& out)
{
    if (!r.object(j, ptr, {"view", "spreadRule", "spread", "nextId", "predictions", "prediction", "leaves", "branches"}))
        return false;
    const size_t errorsBefore = r.errorCount();
    r.field(j, ptr, "view", false, [&](const Json& v, const std::string& p) {
        sketch::SketchCamera c;
        if (!readSketchCamera(r, v, p, c))
            return false;
        out.view = c;
        return true;
    });
    r.field(j, ptr, "spreadRule", false,
            [&](const Json& v, const std::string& p) { return readSpreadRule(r, v, p, out.spreadRule); });
    r.field(j, ptr, "spread", false, [&](const Json& v, const std::string& p) { return boolean(r, v, p, out.spread); });
    bool hasNext = r.field(j, ptr, "nextId", false, [&](const Json& v, const std::string& p) { return r.u32(v, p, out.nextId); }) &&
                   j.contains("nextId");
    r.field(j, ptr, "predictions", false, [&](const Json& v, const std::string& p) { return r.u32(v, p, out.predictions); });
    r.field(j, ptr, "prediction", false, [&](const Json& v, const std::string& p) {
        readPrediction(r, v, p, out.prediction);
        return true;
    });
    r.field(j, ptr, "leaves", false, [&](const Json& v, const std::string& p) {
        sketch::SketchLeaves l;
        readLeaves(r, v, p, l);
        out.leaves = l;
        return true;
    });
    r.field(j, ptr, "branches", false, [&](const Json& v, const std::string& p) {
        if (!v.is_array()) {
            r.wrongType(v, p, "an array of branches");
            return false;
        }
        if (v.size() > sketch::kMaxBranches) {
            r.error(p, "a sketched tree has at most 100000 branches, got " + std::to_string(v.size()));
            return false;
        }
        out.branches.resize(v.size());
        for (size_t i = 0; i < v.size(); ++i)
            readBranch(r, v[i], idx(p, i), out.branches[i]);
        return true;
    });
    if (r.errorCount() != errorsBefore)
        return true;
    if (!hasNext)
        out.nextId = out.branches.empty() ? 0 : out.branches.back().id + 1;
    if (sketch::SketchProblem problem = sketch::checkSketch(out); !problem.ok())
        r.error(ptr + problem.pointer, problem.reason);
    return true;
}

} // namespace scene::detail
