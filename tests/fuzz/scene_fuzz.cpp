// Fuzz target: bytes as a `sylva-scene` file. The loader must refuse or accept without crashing or
// throwing; what it accepts must save and load back equal; small accepted scenes must expand cleanly.
#include "fuzz_support.h"

#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    // Named as if it lay in scenes/, so the shipped presets ("species/oak.json") resolve.
    static const std::string file = (fuzz::sourceDir() / "scenes" / "fuzz.json").string();
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    if (!fuzz::presetsStayInScenes(text, fuzz::sourceDir() / "scenes"))
        return -1;
    scene::LoadResult r = scene::parseScene(text, file);
    fuzz::checkErrors(r.errors);
    if (r.scene.has_value() == !r.errors.empty())
        fuzz::fail("a scene and errors both set, or neither");
    if (!r.scene)
        return 0;
    fuzz::checkSavesBack(*r.scene, file, "loading");
    if (fuzz::cheapToExpand(*r.scene))
        fuzz::checkErrors(scene::expandScene(*r.scene, file).errors);
    return 0;
}
