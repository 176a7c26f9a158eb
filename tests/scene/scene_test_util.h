// Helpers shared by the scene tests: a fresh temporary folder, whole-file reads and a one-tree scene.
#pragma once

#include "growth/scene/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace scene_test {

// A folder under the system temp folder, removed with everything in it when the object dies.
class TempDir {
public:
    TempDir()
    {
        const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string("sylva-scene-") + (info ? info->name() : "test") + "-" +
                           std::to_string(::getpid());
        for (char& c : name)
            if (c == '/')
                c = '_';
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline std::string readBytes(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void writeBytes(const std::filesystem::path& p, const std::string& bytes)
{
    std::ofstream out(p, std::ios::binary);
    out << bytes;
}

// One tree (id 1) of one frustum volume, 6 m tall; `seed` tells documents apart.
inline scene::Scene oneTreeScene(uint64_t seed)
{
    scene::Scene s;
    s.seed = seed;
    scene::Tree t;
    t.id = 1;
    scene::Volume v;
    v.shape = scene::Frustum{{0, 0, 0}, {0, 6, 0}, 4, 2};
    t.volumes.push_back(v);
    s.trees.push_back(t);
    return s;
}

} // namespace scene_test
