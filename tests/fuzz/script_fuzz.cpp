// Fuzz target: bytes as a `sylva-script` edit script (the reader in command_json.cpp), read against the
// empty 160 x 160 m terrain the ecosystem tutorial starts from. Refused cleanly or accepted; an accepted
// script written back (serializeScript) reads to an equal Script.
#include "fuzz_support.h"

#include "growth/scene/command_json.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static const std::filesystem::path folder = fuzz::sourceDir() / "scenes" / "scripts";
    static const scene::Scene context = fuzz::loadShipped(folder / "ecosystem_empty.json");
    static const std::string file = (folder / "fuzz.json").string(); // "../species/oak.json" resolves
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    if (!fuzz::presetsStayInScenes(text, folder))
        return -1;
    scene::ScriptLoadResult r = scene::parseScript(text, file, context);
    fuzz::checkErrors(r.errors);
    if (r.script.has_value() == !r.errors.empty())
        fuzz::fail("a script and errors both set, or neither");
    if (!r.script)
        return 0;
    const std::string saved = scene::serializeScript(*r.script);
    scene::ScriptLoadResult back = scene::parseScript(saved, file, context);
    if (!back.script)
        fuzz::fail("a script does not read back", (back.errors.empty() ? "" : formatError(back.errors[0])) + "\n" + saved);
    if (!(*back.script == *r.script))
        fuzz::fail("a script reads back different", saved);
    return 0;
}
