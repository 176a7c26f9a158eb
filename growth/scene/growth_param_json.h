// Private to sylva_scene: the growth parameters as JSON, read and written by walking the table
// (growth_param_table.h), for the loader, the saver and the edit-script reader and writer.
#pragma once

#include "json_reader.h"
#include "json_write.h"
#include "scene.h"

#include <cstdint>
#include <string>

namespace scene::detail {

struct ParamReading {
    bool ranges = false; // Range rows may be [min, max] (a volume template); else one number
    int budget = 0;      // the scene's branch budget, for the rows that must stay within it
};

// The growth parameters present in obj, with the loader's checks and messages; obj's other keys are
// the caller's to check.
void readGrowthParams(Reader& r, const Json& obj, const std::string& ptr, const ParamReading& how, GrowthParams& g);

// The ParamField bits of the rows present in obj.
uint32_t paramsPresent(const Json& obj);

// The ParamField bits of the rows where a and b differ.
uint32_t paramsDiffering(const GrowthParams& a, const GrowthParams& b);

// Writes the rows named by `bits` into o, each inside its group object; `ranges` as in ParamReading.
void writeGrowthParams(OrderedJson& o, const GrowthParams& g, uint32_t bits, bool ranges);

} // namespace scene::detail
