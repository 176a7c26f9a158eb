#include "look_commands.h"

#include <cmath>

namespace scene::detail {

std::optional<CommandFailure> setSeason(Scene& scene, const SetSeason& c, Revert& revert)
{
    if (c.season && !(std::isfinite(*c.season) && *c.season >= kSeasonMin && *c.season <= kSeasonMax))
        return CommandFailure{"/season", "must be in [0, 3] (0 spring, 1 summer, 2 autumn, 3 winter)"};
    revert.steps.push_back({Revert::Step::Kind::Restore, 0, {}, {}, [old = scene.season](Scene& s) { s.season = old; }});
    scene.season = c.season;
    return std::nullopt;
}

} // namespace scene::detail
