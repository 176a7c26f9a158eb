#include "view/sketch_tool.h"

#include "grown/volume_edits.h"

#include "growth/scene/expand.h"
#include "growth/scene/paint.h"
#include "growth/scene/terrain.h"
#include "growth/sketch/branch_axis.h"
#include "growth/sketch/sketch_camera.h"

#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sylva {

namespace {

constexpr double kClickPixels = 6;       // a press and release closer than this is a click
constexpr double kDoubleClickSeconds = 0.35;
constexpr double kCutEndPixels = 15;     // a single crossing this close to a stroke end is not a cut
constexpr double kClosedPixels = 25;     // a stroke ending this close to its start is closed
constexpr double kBranchPixels = 8;      // how close a click must come to a branch's projected axis
constexpr double kSpreadDegrees = 3;     // turning the view further than this spreads the sketch
constexpr float kOverlayDepth = 0.5f;    // metres in front of the eye where pixel lines are drawn

// The window's camera as a sketch camera in world metres, in window pixels.
sketch::SketchCamera worldCamera(const engine::Camera& c, glm::vec2 size)
{
    sketch::SketchCamera s;
    s.position = glm::dvec3(c.position);
    s.target = glm::dvec3(c.position) + glm::dvec3(glm::normalize(c.forward));
    // Degrees to 1e-4: the scene's 50 degrees stays 50 after its trip through the float radians.
    s.fovY = std::round(double(c.fovY) * 180.0 / 3.14159265358979323846 * 1e4) / 1e4;
    s.width = std::max(int(std::lround(size.x)), 16);
    s.height = std::max(int(std::lround(size.y)), 16);
    return s;
}

std::optional<scene::Tree> sketchedTree(const scene::Scene& document, uint32_t id)
{
    if (!scene::hasTree(document, id))
        return std::nullopt;
    std::optional<scene::Tree> tree = documentTree(document, id);
    return tree && tree->sketch ? tree : std::nullopt;
}

// The (x, z) where the ray first meets the terrain, on the terrain's rectangle.
std::optional<glm::dvec2> terrainPoint(const scene::Scene& document, const PickRay& ray)
{
    auto below = [&](double t) {
        glm::dvec3 p = glm::dvec3(ray.origin) + t * glm::dvec3(ray.dir);
        return p.y <= double(scene::terrainHeight(document, float(p.x), float(p.z)));
    };
    if (below(0))
        return std::nullopt;
    double lo = 0, hi = -1;
    for (double t = 0.25; t < 5000 && hi < 0; t *= 1.05)
        if (below(t))
            hi = t;
        else
            lo = t;
    if (hi < 0)
        return std::nullopt;
    for (int i = 0; i < 40; ++i)
        (below(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    glm::dvec3 p = glm::dvec3(ray.origin) + hi * glm::dvec3(ray.dir);
    if (!scene::onTerrain(document.terrain, p.x, p.z))
        return std::nullopt;
    return glm::dvec2(p.x, p.z);
}

// 1 + the largest id the document gives away (trees, scatters, paint strokes).
uint32_t freeTreeId(const scene::Scene& document) { return scene::nextFreeId(document); }

// The branch whose projected axis passes nearest `pixel`, within kBranchPixels; -1 for none.
int branchUnder(const sketch::SketchTree& tree, const sketch::SketchCamera& local, glm::dvec2 pixel)
{
    sketch::CameraModel cam(local);
    int best = -1;
    double bestDistance = kBranchPixels;
    for (size_t i = 0; i < tree.branches.size(); ++i) {
        std::vector<glm::dvec2> axis;
        for (glm::dvec3 p : sketch::axisOf(tree.branches[i].shape->outline).points) {
            double depth = 0;
            glm::dvec2 q = cam.project(p, &depth);
            if (depth > 0)
                axis.push_back(q);
        }
        if (axis.size() < 2)
            continue;
        sketch::Nearest n = sketch::nearestOnPolyline(axis, pixel);
        if (n.distance < bestDistance) {
            bestDistance = n.distance;
            best = int(i);
        }
    }
    return best;
}

// A window pixel as a world point just in front of the eye: where overlay lines in pixels are drawn.
glm::vec3 overlayPoint(const engine::Camera& camera, glm::vec2 size, glm::dvec2 pixel)
{
    PickRay ray = viewRay(camera, glm::vec2(pixel), size);
    float along = glm::dot(ray.dir, glm::normalize(camera.forward));
    return ray.origin + ray.dir * (kOverlayDepth / std::max(along, 1e-3f));
}

void appendPixelLine(const engine::Camera& camera, glm::vec2 size, const std::vector<glm::dvec2>& pixels,
                     uint32_t color, std::vector<engine::LineVertex>& out)
{
    for (size_t i = 1; i < pixels.size(); ++i) {
        out.push_back({overlayPoint(camera, size, pixels[i - 1]), color});
        out.push_back({overlayPoint(camera, size, pixels[i]), color});
    }
}

// One tree-local polyline projected through `local`, drawn in pixels; parts behind the eye are left out.
void appendProjected(const engine::Camera& camera, glm::vec2 size, const sketch::CameraModel& local,
                     const std::vector<glm::dvec3>& points, uint32_t color, std::vector<engine::LineVertex>& out)
{
    std::vector<glm::dvec2> run;
    for (glm::dvec3 p : points) {
        double depth = 0;
        glm::dvec2 q = local.project(p, &depth);
        if (depth > 0.2) {
            run.push_back(q);
            continue;
        }
        appendPixelLine(camera, size, run, color, out);
        run.clear();
    }
    appendPixelLine(camera, size, run, color, out);
}

uint32_t branchColor(const sketch::SketchBranch& b, const sketch::StrokeTarget& target, bool drawing)
{
    if (drawing && target.branch >= 0 && target.id == b.id)
        return target.erase() ? lineColor(1, 0.15f, 0.1f) : lineColor(1, 0.6f, 0.1f);
    switch (b.kind) {
    case sketch::BranchKind::Predicted: return lineColor(0.3f, 0.8f, 1, 0.9f);
    case sketch::BranchKind::Picked: return lineColor(0.5f, 1, 0.5f);
    case sketch::BranchKind::Sketched: break;
    }
    return lineColor(0.95f, 0.95f, 0.95f);
}

double angleDegrees(glm::dvec3 a, glm::dvec3 b)
{
    double c = glm::dot(glm::normalize(a), glm::normalize(b));
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

scene::SketchEdit sketchEdit(uint32_t tree, scene::SketchOp op)
{
    scene::SketchEdit e;
    e.tree = tree;
    e.op = op;
    return e;
}

} // namespace

const char* SketchTool::prompt() const
{
    if (!tree_)
        return "click the terrain to plant a sketched tree";
    if (waiting_)
        return "draw the branch's second outline";
    return "outlines draw branches, a stroke across cuts, a loop picks; double-click or G suggests";
}

void SketchTool::reset()
{
    drawing_ = false;
    stroke_.clear();
    target_ = {};
    waiting_.reset();
    pendingColor_.reset();
}

void SketchTool::apply(ToolContext& context, const scene::Command& command)
{
    std::string error = context.live.apply(command);
    context.ui.status = error;
    context.ui.activeWidget = 0;
    if (!error.empty())
        std::fprintf(stderr, "sketch: %s: %s\n", scene::commandName(command), error.c_str());
    else if (std::holds_alternative<scene::SketchEdit>(command))
        context.report.sketchEdits++;
}

std::optional<scene::Tree> SketchTool::activeTree(ToolContext& context)
{
    if (context.selected != seenSelection_) {
        seenSelection_ = context.selected;
        tree_.reset(); // another tree was selected: a click on the terrain plants a new one
        if (context.selected && context.grown.trees[*context.selected].spec.sketch)
            tree_ = context.grown.trees[*context.selected].id;
        waiting_.reset();
    }
    if (!tree_)
        return std::nullopt;
    if (!context.selected)
        if (std::optional<size_t> grown = context.live.indexOf(*tree_)) {
            // A planted tree has finished growing: select it, so it is highlighted and framed like any.
            context.selected = seenSelection_ = *grown;
        }
    std::optional<scene::Tree> tree = sketchedTree(context.live.document(), *tree_);
    if (!tree)
        tree_.reset(); // undone or deleted
    return tree;
}

void SketchTool::pointer(const PointerEvent& event, ToolContext& context)
{
    viewport_ = event.windowSize;
    if (!drawing_)
        if (std::optional<scene::Tree> tree = activeTree(context))
            spreadIfTurned(event, context, *tree);
    if (event.leftPressed)
        press(event, context);
    else if (drawing_ && event.leftDown)
        extend(event.position);
    else if (drawing_)
        release(event, context);
}

void SketchTool::plant(const PointerEvent& event, ToolContext& context)
{
    const scene::Scene& document = context.live.document();
    std::optional<glm::dvec2> at = terrainPoint(document, event.ray);
    if (!at) {
        context.ui.status = "click the terrain to plant a sketched tree";
        return;
    }
    scene::Tree tree;
    tree.id = freeTreeId(document);
    tree.position = {at->x, at->y};
    tree.sketch = sketch::SketchTree{};
    apply(context, scene::AddTree{tree});
    if (!scene::hasTree(document, tree.id))
        return;
    // LiveForest does not grow a tree added in the window (docs/forest.md): the overlay draws it, and
    // it is selected only if it is in the grown scene.
    context.selected = context.live.indexOf(tree.id);
    seenSelection_ = context.selected;
    tree_ = tree.id;
    waiting_.reset();
    context.ui.status = "planted sketched tree " + std::to_string(tree.id);
}

void SketchTool::press(const PointerEvent& event, ToolContext& context)
{
    const glm::dvec2 at(event.position);
    doublePress_ = event.time - lastPress_ < kDoubleClickSeconds && glm::length(at - lastPressAt_) < kClickPixels;
    lastPress_ = doublePress_ ? -1e9 : event.time; // a third press starts a new double click
    lastPressAt_ = at;
    std::optional<scene::Tree> tree = activeTree(context);
    if (!tree) {
        plant(event, context);
        return;
    }
    drawing_ = true;
    strokeModifiers_ = event.modifiers;
    stroke_ = {at};
    strokeWorld_ = worldCamera(event.camera, event.windowSize);
    strokeLocal_ = scene::treeLocalSketchCamera(context.live.document(), *tree, strokeWorld_);
    strokeTree_ = *tree->sketch;
    hits_.begin(strokeTree_, strokeLocal_);
    hits_.add(at);
    target_ = {};
}

void SketchTool::extend(glm::vec2 position)
{
    const glm::dvec2 at(position);
    if (at == stroke_.back())
        return;
    stroke_.push_back(at);
    hits_.add(at);
    target_ = hits_.target();
}

void SketchTool::release(const PointerEvent& event, ToolContext& context)
{
    extend(event.position);
    drawing_ = false;
    std::optional<scene::Tree> tree = activeTree(context);
    if (!tree)
        return; // undone while drawing
    if (sketch::lengthOf(stroke_) < kClickPixels)
        click(context, *tree);
    else
        finishStroke(context, *tree);
    target_ = {};
}

bool SketchTool::cuts() const
{
    if (target_.branch < 0)
        return false;
    if (target_.erase())
        return true;
    sketch::Axis axis = sketch::axisOf(strokeTree_.branches[size_t(target_.branch)].shape->outline);
    glm::dvec2 at = sketch::CameraModel(strokeLocal_).project(sketch::pointAt(axis, target_.cutAt));
    return glm::length(at - stroke_.front()) > kCutEndPixels && glm::length(at - stroke_.back()) > kCutEndPixels;
}

bool SketchTool::lassoes() const
{
    if (stroke_.size() < 3 || glm::length(stroke_.back() - stroke_.front()) > kClosedPixels ||
        sketch::lengthOf(stroke_) < 3 * kClosedPixels)
        return false;
    sketch::SketchTree trial = strokeTree_;
    return sketch::pickLasso(trial, strokeLocal_, stroke_).ok;
}

void SketchTool::finishStroke(ToolContext& context, const scene::Tree& tree)
{
    scene::SketchEdit edit = sketchEdit(tree.id, scene::SketchOp::Stroke);
    edit.camera = strokeWorld_;
    if (strokeModifiers_ & kCtrl) {
        // Ctrl: a closed stroke is the leaf shape every leaf of this tree takes (only its 2D shape counts).
        edit.op = scene::SketchOp::LeafShape;
        edit.camera.reset();
        edit.points = stroke_;
        waiting_.reset();
        apply(context, edit);
        return;
    }
    if (strokeModifiers_ & (kShift | kAlt)) {
        // Shift: a twig from this one stroke; Alt: an envelope the limbs stretch to.
        edit.op = (strokeModifiers_ & kShift) ? scene::SketchOp::Twig : scene::SketchOp::Envelope;
        edit.points = stroke_;
        waiting_.reset();
        apply(context, edit);
        return;
    }
    const bool cut = cuts();
    if (cut || lassoes()) {
        edit.op = cut ? scene::SketchOp::Stroke : scene::SketchOp::Pick;
        edit.points = stroke_;
        waiting_.reset();
        apply(context, edit);
        return;
    }
    if (!waiting_ || waiting_->camera != strokeWorld_) {
        waiting_ = WaitingOutline{stroke_, strokeWorld_}; // the view moved: this outline starts a new pair
        context.ui.status = "first outline drawn: draw the second";
        return;
    }
    edit.op = scene::SketchOp::Branch;
    edit.left = waiting_->points;
    edit.right = stroke_;
    waiting_.reset();
    apply(context, edit);
}

void SketchTool::click(ToolContext& context, const scene::Tree& tree)
{
    const sketch::SketchTree& s = *tree.sketch;
    int branch = branchUnder(s, strokeLocal_, stroke_.front());
    if (doublePress_) {
        bool pickedByFirst = branch >= 0 && clickPicked_ == s.branches[size_t(branch)].id;
        clickPicked_.reset();
        if (branch >= 0 && !pickedByFirst)
            growSuggestions(context, tree, branch);
        return;
    }
    clickPicked_.reset();
    if (branch < 0 || s.branches[size_t(branch)].kind != sketch::BranchKind::Predicted)
        return;
    scene::SketchEdit edit = sketchEdit(tree.id, scene::SketchOp::Pick);
    edit.branches = {s.branches[size_t(branch)].id};
    apply(context, edit);
    clickPicked_ = edit.branches[0];
}

void SketchTool::growSuggestions(ToolContext& context, const scene::Tree& tree, int branch)
{
    const sketch::SketchTree& s = *tree.sketch;
    const sketch::SketchBranch& b = s.branches[size_t(branch)];
    scene::SketchEdit edit = sketchEdit(tree.id, scene::SketchOp::Predict);
    edit.branch = b.id;
    if (b.kind == sketch::BranchKind::Predicted) {
        edit.op = scene::SketchOp::Pick;
        edit.branches = {b.id};
    } else if (b.parent != sketch::kNoParent && s.prediction.branch == b.id) {
        edit.op = scene::SketchOp::Propagate;
    }
    apply(context, edit);
}

void SketchTool::suggest(const PointerEvent& event, ToolContext& context)
{
    std::optional<scene::Tree> tree = activeTree(context);
    if (!tree || drawing_)
        return;
    sketch::SketchCamera local = scene::treeLocalSketchCamera(context.live.document(), *tree,
                                                              worldCamera(event.camera, event.windowSize));
    int branch = branchUnder(*tree->sketch, local, glm::dvec2(event.position));
    if (branch >= 0)
        growSuggestions(context, *tree, branch);
}

void SketchTool::spreadIfTurned(const PointerEvent& event, ToolContext& context, const scene::Tree& tree)
{
    const sketch::SketchTree& s = *tree.sketch;
    if (s.spread || !s.view || s.branches.size() < 2 ||
        std::count(spread_.begin(), spread_.end(), std::pair(tree.id, *s.view)) > 0)
        return;
    sketch::SketchCamera local = scene::treeLocalSketchCamera(context.live.document(), tree,
                                                              worldCamera(event.camera, event.windowSize));
    if (angleDegrees(local.target - local.position, s.view->target - s.view->position) <= kSpreadDegrees)
        return;
    spread_.emplace_back(tree.id, *s.view);
    waiting_.reset();
    apply(context, sketchEdit(tree.id, scene::SketchOp::Spread));
}

void SketchTool::appendOverlay(const ToolContext& context, const engine::Camera& camera,
                               std::vector<engine::LineVertex>& out) const
{
    if (!context.overlaysVisible)
        return;
    const uint32_t strokeColor = lineColor(1, 1, 0.2f), waitingColor = lineColor(1, 0.8f, 0.3f);
    if (tree_) {
        const scene::Scene& document = context.live.document();
        if (std::optional<scene::Tree> tree = sketchedTree(document, *tree_)) {
            sketch::CameraModel local(scene::treeLocalSketchCamera(document, *tree, worldCamera(camera, viewport_)));
            for (const sketch::SketchBranch& b : tree->sketch->branches) {
                uint32_t color = branchColor(b, target_, drawing_);
                appendProjected(camera, viewport_, local, b.shape->outline.left, color, out);
                appendProjected(camera, viewport_, local, b.shape->outline.right, color, out);
            }
        }
    }
    if (waiting_ && waiting_->camera == worldCamera(camera, viewport_))
        appendPixelLine(camera, viewport_, waiting_->points, waitingColor, out);
    if (drawing_)
        appendPixelLine(camera, viewport_, stroke_, strokeColor, out);
}

void SketchTool::drawPanel(ToolContext& context)
{
    std::optional<scene::Tree> tree = activeTree(context);
    ImGui::SetNextWindowPos(ImVec2(10, 260), ImGuiCond_FirstUseEver);
    ImGui::Begin("Sketch", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    if (!tree) {
        ImGui::TextWrapped("%s", prompt());
        ImGui::End();
        return;
    }
    const sketch::SketchTree& s = *tree->sketch;
    size_t predicted = std::count_if(s.branches.begin(), s.branches.end(), [](const sketch::SketchBranch& b) {
        return b.kind == sketch::BranchKind::Predicted;
    });
    ImGui::Text("sketched tree %u: %zu branches, %zu predicted%s", tree->id, s.branches.size(), predicted,
                s.spread ? ", spread" : "");
    glm::dvec3 current = pendingColor_.value_or(s.leaves ? s.leaves->color : sketch::SketchLeaves{}.color);
    float color[3] = {float(current.x), float(current.y), float(current.z)};
    auto tidy = [](float v) { return std::round(double(v) * 1e4) / 1e4; }; // short numbers in the file
    if (ImGui::ColorEdit3("leaf colour", color))
        pendingColor_ = glm::dvec3(tidy(color[0]), tidy(color[1]), tidy(color[2]));
    if (pendingColor_ && !ImGui::IsAnyItemActive()) {
        // On release of the picker: one command, one undo step.
        scene::SketchEdit edit = sketchEdit(tree->id, scene::SketchOp::Leaves);
        edit.leaves = s.leaves.value_or(sketch::SketchLeaves{});
        edit.leaves.color = *pendingColor_;
        pendingColor_.reset();
        apply(context, edit);
    }
    if (ImGui::Button("new tree (next terrain click)")) {
        tree_.reset();
        context.selected.reset();
        reset();
    }
    if (!context.ui.status.empty())
        ImGui::TextWrapped("%s", context.ui.status.c_str());
    ImGui::End();
}

} // namespace sylva
