#include "cli/cli_args.h"

#include <algorithm>
#include <charconv>
#include <filesystem>

namespace sylva {

CliArgs::CliArgs(int argc, char** argv, std::vector<std::string> valued, std::vector<std::string> flags)
    : valued_(std::move(valued)), flags_(std::move(flags))
{
    auto has = [](const std::vector<std::string>& list, const std::string& name) {
        return std::find(list.begin(), list.end(), name) != list.end();
    };
    auto fail = [this](std::string message) {
        if (error_.empty())
            error_ = std::move(message);
    };
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        std::string name, dashes = "--";
        if (arg.size() == 2 && arg[0] == '-' && arg[1] != '-' && has(valued_, arg.substr(1))) {
            name = arg.substr(1); // a short option such as -o
            dashes = "-";
        } else if (arg.size() >= 3 && arg.compare(0, 2, "--") == 0) {
            name = arg.substr(2);
        } else {
            positional_.push_back(arg);
            continue;
        }
        std::optional<std::string> inlineValue;
        if (size_t eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        const std::string spelled = dashes + name; // as the user wrote it, for the messages
        if (has(flags_, name) && !inlineValue) {
            setFlags_.push_back(name);
        } else if (has(flags_, name)) {
            fail("option " + spelled + " takes no value");
        } else if (!has(valued_, name)) {
            fail("unknown option " + spelled);
        } else if (!inlineValue && i + 1 >= argc) {
            fail("option " + spelled + " needs a value");
        } else {
            std::string v = inlineValue ? *inlineValue : std::string(argv[++i]);
            // No option gives an empty value a meaning: refused here, once for every command, so that
            // `--camera "$UNSET"` cannot quietly fall back to the default camera.
            if (v.empty())
                fail("option " + spelled + " needs a value, not an empty one");
            values_.emplace_back(name, std::move(v));
        }
    }
}

bool CliArgs::flag(const std::string& name) const
{
    return std::find(setFlags_.begin(), setFlags_.end(), name) != setFlags_.end();
}

std::optional<std::string> CliArgs::value(const std::string& name) const
{
    std::optional<std::string> last;
    for (const auto& [key, v] : values_)
        if (key == name)
            last = v;
    return last;
}

int64_t CliArgs::integer(const std::string& name, int64_t fallback, int64_t lo, int64_t hi)
{
    std::optional<std::string> v = value(name);
    if (!v)
        return fallback;
    int64_t x = 0;
    auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
    if (ec != std::errc() || end != v->data() + v->size() || x < lo || x > hi) {
        if (error_.empty())
            error_ = "--" + name + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], not '" + *v + "'";
        return fallback;
    }
    return x;
}

std::string findDataFile(const std::string& relative)
{
    std::error_code ec;
    if (std::filesystem::exists(relative, ec))
        return relative;
    std::filesystem::path built = std::filesystem::path(SYLVA_SOURCE_DIR) / relative;
    if (std::filesystem::exists(built, ec))
        return built.string();
    return relative;
}

} // namespace sylva
