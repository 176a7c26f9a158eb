#include "understory_commands.h"

#include "understory_json.h"

#include <algorithm>
#include <utility>

namespace scene::detail {
namespace {

CommandFailure failure(std::string field, std::string reason) { return {std::move(field), std::move(reason)}; }

// The layer's index, or nullopt.
std::optional<size_t> findLayer(const Scene& scene, const std::string& name)
{
    auto it = std::find_if(scene.understory.begin(), scene.understory.end(),
                           [&](const UnderstoryLayer& l) { return l.name == name; });
    if (it == scene.understory.end())
        return std::nullopt;
    return size_t(it - scene.understory.begin());
}

CommandFailure noLayer(const std::string& field, const std::string& name)
{
    return failure(field, "no understory layer named \"" + name + "\"");
}

// A value as the loader checks it (ranges, non-finite numbers, counts, the name's form), by writing it
// as the saver would and reading it back at `ptr`.
template <class T, class Write, class Read>
std::optional<CommandFailure> checkValue(const T& value, const std::string& ptr, Write write, Read read)
{
    std::vector<LoadError> errors;
    Reader r("", errors);
    T back;
    read(r, Json(write(value)), ptr, back);
    if (!errors.empty())
        return failure(errors[0].pointer, errors[0].reason);
    if (!(back == value))
        return failure(ptr, "would not save and load back unchanged");
    return std::nullopt;
}

void restoreStep(Revert& revert, std::function<void(Scene&)> restore)
{
    revert.steps.push_back({Revert::Step::Kind::Restore, 0, {}, {}, std::move(restore)});
}

} // namespace

std::optional<CommandFailure> setUnderstoryLayer(Scene& scene, const SetUnderstoryLayer& c, Revert& revert)
{
    auto read = [](Reader& r, const Json& j, const std::string& p, UnderstoryLayer& l) {
        return readUnderstoryLayer(r, j, p, {}, l);
    };
    if (std::optional<CommandFailure> f = checkValue(c.layer, "/layer", understoryLayerJson, read))
        return f;
    std::optional<size_t> at = findLayer(scene, c.layer.name);
    if (!at && scene.understory.size() >= kMaxUnderstoryLayers)
        return failure("", "the understory has " + std::to_string(kMaxUnderstoryLayers) + " layers, the most it may have");
    std::vector<UnderstoryLayer> layers = scene.understory;
    if (at)
        layers[*at] = c.layer;
    else
        layers.push_back(c.layer);
    if (std::optional<std::string> bound = tuftBoundError(layers, scene.terrain))
        return failure("/layer/density", *bound);
    if (at) {
        restoreStep(revert, [i = *at, old = std::move(scene.understory[*at])](Scene& s) { s.understory[i] = old; });
        scene.understory[*at] = c.layer;
    } else {
        restoreStep(revert, [](Scene& s) { s.understory.pop_back(); });
        scene.understory.push_back(c.layer);
    }
    return std::nullopt;
}

std::optional<CommandFailure> deleteUnderstoryLayer(Scene& scene, const DeleteUnderstoryLayer& c, Revert& revert)
{
    std::optional<size_t> at = findLayer(scene, c.name);
    if (!at)
        return noLayer("/name", c.name);
    auto it = scene.understory.begin() + std::ptrdiff_t(*at);
    restoreStep(revert, [i = *at, old = std::move(*it)](Scene& s) {
        s.understory.insert(s.understory.begin() + std::ptrdiff_t(i), old);
    });
    scene.understory.erase(it);
    return std::nullopt;
}

std::optional<CommandFailure> understoryStroke(Scene& scene, const UnderstoryStroke& c, Revert& revert)
{
    std::optional<size_t> at = findLayer(scene, c.layer);
    if (!at)
        return noLayer("/layer", c.layer);
    UnderstoryLayer& layer = scene.understory[*at];
    if (layer.strokes.size() >= kMaxStrokes)
        return failure("", "layer \"" + c.layer + "\" has " + std::to_string(kMaxStrokes) +
                               " strokes, the most a layer may have");
    if (std::optional<CommandFailure> f = checkValue(c.stroke, "/stroke", coverStrokeJson, readCoverStroke))
        return f;
    // Undone by dropping the layer's last stroke, so an undo step holds no copy of the strokes before it.
    restoreStep(revert, [i = *at](Scene& s) { s.understory[i].strokes.pop_back(); });
    layer.strokes.push_back(c.stroke);
    return std::nullopt;
}

} // namespace scene::detail
