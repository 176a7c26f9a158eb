#include "sketch_json.h"

#include "growth/sketch/shape_ratio.h"

namespace scene::detail {
namespace {

using Out = OrderedJson;

Out pointJson(glm::dvec3 p) { return Out::array({p.x, p.y, p.z}); }

Out pointsJson(const std::vector<glm::dvec3>& points)
{
    Out a = Out::array();
    for (glm::dvec3 p : points)
        a.push_back(pointJson(p));
    return a;
}

Out branchJson(const sketch::SketchBranch& b)
{
    Out o = Out::object();
    o["id"] = b.id;
    if (b.parent != sketch::kNoParent) {
        o["parent"] = b.parent;
        o["position"] = b.position;
    }
    if (b.kind != sketch::BranchKind::Sketched)
        o["kind"] = sketch::kindName(b.kind);
    o["left"] = pointsJson(b.shape->outline.left);
    o["right"] = pointsJson(b.shape->outline.right);
    if (b.shape->drawn)
        o["drawn"] = Out{{"left", pointsJson(b.shape->drawn->left)}, {"right", pointsJson(b.shape->drawn->right)}};
    return o;
}

} // namespace

Out sketchCameraJson(const sketch::SketchCamera& c)
{
    Out o = Out::object();
    o["position"] = pointJson(c.position);
    o["target"] = pointJson(c.target);
    o["fovY"] = c.fovY;
    o["width"] = c.width;
    o["height"] = c.height;
    return o;
}

Out strokeJson(const std::vector<glm::dvec2>& stroke)
{
    Out a = Out::array();
    for (glm::dvec2 p : stroke)
        a.push_back(Out::array({p.x, p.y}));
    return a;
}

Out sketchJson(const sketch::SketchTree& t)
{
    Out o = Out::object();
    if (t.view)
        o["view"] = sketchCameraJson(*t.view);
    if (t.spreadRule == sketch::SpreadRule::Thesis)
        o["spreadRule"] = "thesis";
    if (t.spread)
        o["spread"] = true;
    o["nextId"] = t.nextId;
    if (t.predictions)
        o["predictions"] = t.predictions;
    if (t.prediction != sketch::Prediction{})
        o["prediction"] = Out{{"branch", t.prediction.branch},
                              {"shape", sketch::shapeName(t.prediction.shape)},
                              {"fresh", t.prediction.fresh}};
    if (t.leaves) {
        o["leaves"] = Out{{"color", pointJson(t.leaves->color)}, {"size", t.leaves->size}, {"perBranch", t.leaves->perBranch}};
        if (!t.leaves->blade.empty())
            o["leaves"]["blade"] = t.leaves->blade;
    }
    Out branches = Out::array();
    for (const sketch::SketchBranch& b : t.branches)
        branches.push_back(branchJson(b));
    o["branches"] = std::move(branches);
    return o;
}

} // namespace scene::detail
