// --tile I/N or --tile X0,Z0,X1,Z1, shared by sylva grow and sylva export (docs/tiles.md).
#pragma once

#include "cli/cli_args.h"
#include "growth/scene/tile.h"

#include <optional>
#include <string>

namespace sylva {

// The tile the arguments name (nullopt without --tile). False, with `error` set, when --tile is
// malformed.
bool readTileOption(const CliArgs& args, std::optional<scene::TileChoice>& tile, std::string& error);

} // namespace sylva
