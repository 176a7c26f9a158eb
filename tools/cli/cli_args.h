// A small command-line parser for sylva's subcommands: `--name value`, `--name=value`, `-n value` for a
// one-letter option, and flags; positional arguments in order. Errors are returned, never thrown, and name the option.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sylva {

class CliArgs {
public:
    // `valued` lists the options that take a value, `flags` those that do not (names without "--").
    CliArgs(int argc, char** argv, std::vector<std::string> valued, std::vector<std::string> flags);

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }

    bool flag(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;
    const std::vector<std::string>& positional() const { return positional_; }

    // Integer option within [lo, hi]; records an error (and returns fallback) when it is not one.
    int64_t integer(const std::string& name, int64_t fallback, int64_t lo, int64_t hi);

private:
    std::vector<std::string> valued_, flags_;
    std::vector<std::pair<std::string, std::string>> values_;
    std::vector<std::string> setFlags_;
    std::vector<std::string> positional_;
    std::string error_;
};

// Finds a file shipped in the source tree (e.g. "scenes/forest.json"): the path itself if it
// exists, else relative to the source folder this sylva was built from.
std::string findDataFile(const std::string& relative);

} // namespace sylva
