#include "look.h"

#include <iterator>

namespace scene {

std::optional<SpeciesLook> speciesLookFromName(std::string_view name)
{
    for (size_t i = 0; i < std::size(kSpeciesLookNames); ++i)
        if (name == kSpeciesLookNames[i])
            return SpeciesLook(i);
    return std::nullopt;
}

} // namespace scene
