#include "device_choice.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <system_error>

namespace engine {

namespace {

std::string lower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

bool allDigits(std::string_view s)
{
    return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

[[noreturn]] void noMatch(std::string_view choice, std::string_view why, std::span<const DeviceCandidate> devices)
{
    std::string message = "--device '" + std::string(choice) + "': " + std::string(why) + "; devices:";
    for (size_t i = 0; i < devices.size(); ++i)
        message += "\n  " + std::to_string(i) + ": " + devices[i].name + (devices[i].cpu ? " (lavapipe)" : "");
    if (devices.empty())
        message += " none";
    throw DeviceChoiceError(message);
}

} // namespace

size_t chooseDevice(std::string_view choice, std::span<const DeviceCandidate> devices)
{
    if (choice.empty())
        noMatch(choice, "no device named", devices);
    if (allDigits(choice)) {
        size_t index = 0;
        const auto [end, error] = std::from_chars(choice.data(), choice.data() + choice.size(), index);
        if (error == std::errc() && index < devices.size())
            return index;
        noMatch(choice, "no device with that index", devices);
    }
    const std::string wanted = lower(choice);
    for (size_t i = 0; i < devices.size(); ++i) {
        const bool named = lower(devices[i].name).find(wanted) != std::string::npos;
        if (named || (wanted == "lavapipe" && devices[i].cpu))
            return i;
    }
    noMatch(choice, "no device name contains it", devices);
}

} // namespace engine
