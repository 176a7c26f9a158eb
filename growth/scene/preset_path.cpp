#include "preset_path.h"

#include <system_error>

namespace scene {
namespace {

namespace fs = std::filesystem;

// Absolute and without "." or "..": the loader resolves a preset lexically (folder / path, normalised).
fs::path absoluteFolder(const fs::path& folder)
{
    std::error_code ec;
    fs::path a = fs::absolute(folder.empty() ? fs::path(".") : folder, ec);
    if (ec)
        return folder;
    a = a.lexically_normal();
    return a.has_filename() ? a : a.parent_path(); // "dir/" as "dir"
}

bool sameFolder(const fs::path& a, const fs::path& b)
{
    std::error_code ec;
    fs::path ca = fs::weakly_canonical(a, ec);
    if (ec)
        return a == b;
    fs::path cb = fs::weakly_canonical(b, ec);
    return ec ? a == b : ca == cb;
}

} // namespace

std::string rebasePresetPath(const std::string& preset, const fs::path& from, const fs::path& to)
{
    const fs::path written(preset);
    const fs::path a = absoluteFolder(from), b = absoluteFolder(to);
    if (written.is_absolute() || sameFolder(a, b))
        return preset;
    const fs::path file = (a / written).lexically_normal();
    const fs::path relative = file.lexically_relative(b);
    return relative.empty() ? file.string() : relative.string();
}

} // namespace scene
