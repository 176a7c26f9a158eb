#include "weather_commands.h"

#include "weather_json.h"

#include <utility>

namespace scene::detail {
namespace {

// A value as the loader checks it (ranges, non-finite numbers), by writing it as the saver would and
// reading it back with the loader's own reader; pointers are the command's keys ("/wind/strength").
template <class T, class ReadFn, class WriteFn>
std::optional<CommandFailure> checkValues(const T& value, const char* name, ReadFn read, WriteFn write)
{
    std::vector<LoadError> errors;
    Reader r("", errors);
    T back;
    const std::string ptr = std::string("/") + name;
    read(r, Json(write(value)), ptr, back);
    if (!errors.empty())
        return CommandFailure{errors[0].pointer, std::string("the ") + name + " would be invalid: " + errors[0].reason};
    if (!(back == value))
        return CommandFailure{ptr, std::string("the ") + name + " would not save and load back unchanged"};
    return std::nullopt;
}

} // namespace

std::optional<CommandFailure> setWind(Scene& scene, const SetWind& c, Revert& revert)
{
    if (c.wind)
        if (std::optional<CommandFailure> f = checkValues(*c.wind, "wind", readWind, windJson))
            return f;
    std::optional<Wind> old = std::exchange(scene.wind, c.wind);
    revert.steps.push_back({Revert::Step::Kind::Restore, 0, {}, {}, [old](Scene& s) { s.wind = old; }});
    return std::nullopt;
}

std::optional<CommandFailure> setSky(Scene& scene, const SetSky& c, Revert& revert)
{
    if (c.sky)
        if (std::optional<CommandFailure> f = checkValues(*c.sky, "sky", readSky, skyJson))
            return f;
    std::optional<Sky> old = std::exchange(scene.sky, c.sky);
    revert.steps.push_back({Revert::Step::Kind::Restore, 0, {}, {}, [old](Scene& s) { s.sky = old; }});
    return std::nullopt;
}

} // namespace scene::detail
