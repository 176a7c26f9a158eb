#include "cli/tile_option.h"

namespace sylva {

bool readTileOption(const CliArgs& args, std::optional<scene::TileChoice>& tile, std::string& error)
{
    std::optional<std::string> text = args.value("tile");
    if (!text)
        return true;
    std::string why;
    tile = scene::parseTile(*text, why);
    if (!tile)
        error = "--tile " + *text + ": " + why;
    return tile.has_value();
}

} // namespace sylva
