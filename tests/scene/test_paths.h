// Where the scene tests find the source tree's scenes and fixtures.
#pragma once

#include <filesystem>
#include <string>

namespace scene_test {

inline std::filesystem::path sourceDir() { return SYLVA_SOURCE_DIR; }
inline std::filesystem::path badFixture(const std::string& name) { return sourceDir() / "tests/scenes/bad" / name; }

} // namespace scene_test
