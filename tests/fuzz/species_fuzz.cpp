// Fuzz target: bytes as a `sylva-species` preset file. Refused cleanly or accepted; an accepted preset
// saved as a species file (serializeSpeciesFile) loads back equal, and as a fresh preset
// (speciesPresetText) equal but for its seed name, which a preset does not keep.
#include "fuzz_support.h"

#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"
#include "growth/scene/species_preset.h"

#include <cstddef>
#include <cstdint>

namespace {

void checkLoadsBack(const std::string& saved, const scene::Species& expected, const char* writer)
{
    scene::SpeciesLoadResult back = scene::parseSpeciesFile(saved, "fuzz.json");
    if (!back.species)
        fuzz::fail(std::string(writer) + "'s text does not load back",
                   (back.errors.empty() ? "" : formatError(back.errors[0])) + "\n" + saved);
    if (!(*back.species == expected))
        fuzz::fail(std::string(writer) + "'s text loads back different", saved);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    scene::SpeciesLoadResult r = scene::parseSpeciesFile(text, "fuzz.json");
    fuzz::checkErrors(r.errors);
    if (r.species.has_value() == !r.errors.empty())
        fuzz::fail("a species and errors both set, or neither");
    if (!r.species)
        return 0;
    checkLoadsBack(scene::serializeSpeciesFile(*r.species), *r.species, "serializeSpeciesFile");
    scene::Species fresh = *r.species;
    fresh.seedName.reset();
    checkLoadsBack(scene::speciesPresetText(*r.species), fresh, "speciesPresetText");
    return 0;
}
