// Private to sylva_scene: the loader's reading of one tree and its volumes, shared by the scene loader
// (tree_read.cpp, where it is defined), the tree check behind edit commands (checkTree) and the
// edit-script reader (command_json.cpp), so a value an edit gives is checked exactly as a file's.
#pragma once

#include "json_reader.h"
#include "scene.h"

#include <initializer_list>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace scene::detail {

class TreeReader {
public:
    // `species` holds the names a tree may refer to; all three must outlive the reader.
    TreeReader(Reader& r, int branchBudget, const Terrain& terrain, const std::set<std::string>& species)
        : r_(r), budget_(branchBudget), terrain_(terrain), species_(species)
    {
    }

    // A tree object (scenes/README.md, Trees). False when j is not an object (nothing read); idOk
    // tells whether the id could be read. Problems are reported through the Reader.
    bool readTree(const Json& j, const std::string& ptr, Tree& t, bool& idOk);

    // One volume object; false when j is not an object. Its parent and attach are checked against the
    // other volumes of its tree only by checkVolumeGraph().
    bool readVolume(const Json& j, const std::string& ptr, Volume& v);

    // The drawn form's "lines" object.
    void readLines(const Json& j, const std::string& ptr, Lines& l);

    // Kinds, parents and attach points of one tree's volumes; `ptr` is the volumes array's pointer.
    void checkVolumeGraph(const std::vector<Volume>& vs, const std::vector<bool>& readOk, const std::string& ptr);

    // Volumes that pass every check above as the grower takes them (single precision, stacked ones
    // aligned): the first it refuses is reported at its own pointer, not only the tree's at expansion.
    void checkGrowable(const std::vector<Volume>& vs, const std::string& ptr);

    // The growth-parameter keys present in obj (an explicit volume's: fixed tropisms); obj's other keys
    // are the caller's to check.
    void readParams(const Json& obj, const std::string& ptr, GrowthParams& g);

    // Whether a tree may hold a "sketch" (scene format version 2; edit scripts always).
    void allowSketches(bool allow) { sketches_ = allow; }

private:
    Reader& r_;
    int budget_;
    const Terrain& terrain_;
    const std::set<std::string>& species_;
    bool sketches_ = true;
};

} // namespace scene::detail
