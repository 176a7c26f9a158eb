// `--device` choices against made-up device lists (no Vulkan needed).
#include "vk/device_choice.h"
#include "vk/vk_check.h"

#include <gtest/gtest.h>

#include <type_traits>
#include <vector>

namespace {

using engine::chooseDevice;
using engine::DeviceCandidate;
using engine::DeviceChoiceError;

const std::vector<DeviceCandidate> kDevices = {
    {"NVIDIA GeForce RTX 4090", false},
    {"llvmpipe (LLVM 15.0.6, 256 bits)", true},
    {"AMD Radeon RX 7900 XTX (RADV NAVI31)", false},
};

std::string errorFor(std::string_view choice, const std::vector<DeviceCandidate>& devices = kDevices)
{
    try {
        chooseDevice(choice, devices);
    } catch (const DeviceChoiceError& e) {
        return e.what();
    }
    ADD_FAILURE() << "'" << choice << "' was accepted";
    return {};
}

TEST(DeviceChoice, DigitsAreAnIndexOnly)
{
    EXPECT_EQ(chooseDevice("0", kDevices), 0u);
    EXPECT_EQ(chooseDevice("2", kDevices), 2u);
    EXPECT_EQ(chooseDevice("001", kDevices), 1u);
    // "15" is in llvmpipe's name (LLVM 15) and "4090" in the first device's: as an index they name
    // no device, and never match a name.
    errorFor("15");
    errorFor("4090");
    errorFor("3");
    errorFor("99999999999999999999999"); // too large for any index, not a wrap-around
}

TEST(DeviceChoice, NamesMatchAsCaseInsensitiveSubstrings)
{
    EXPECT_EQ(chooseDevice("nvidia", kDevices), 0u);
    EXPECT_EQ(chooseDevice("RADV", kDevices), 2u);
    EXPECT_EQ(chooseDevice("radv navi", kDevices), 2u);
    EXPECT_EQ(chooseDevice("LLVMpipe", kDevices), 1u);
    // Not all digits, so a name: the first device whose name holds "15.0".
    EXPECT_EQ(chooseDevice("15.0", kDevices), 1u);
    EXPECT_EQ(chooseDevice("-1", std::vector<DeviceCandidate>{{"gpu -1 edition", false}}), 0u);
}

TEST(DeviceChoice, FirstMatchInEnumerationOrder)
{
    const std::vector<DeviceCandidate> twins = {{"Intel(R) UHD Graphics", false}, {"Intel(R) Arc A770", false}};
    EXPECT_EQ(chooseDevice("intel", twins), 0u);
    EXPECT_EQ(chooseDevice("arc", twins), 1u);
}

TEST(DeviceChoice, LavapipeNamesTheCpuDevice)
{
    EXPECT_EQ(chooseDevice("lavapipe", kDevices), 1u);
    EXPECT_EQ(chooseDevice("Lavapipe", kDevices), 1u);
    // Found by the CPU flag even when the name does not say llvmpipe.
    const std::vector<DeviceCandidate> renamed = {{"GPU", false}, {"software rasterizer", true}};
    EXPECT_EQ(chooseDevice("lavapipe", renamed), 1u);
    errorFor("lavapipe", {{"GPU", false}});
}

TEST(DeviceChoice, UnknownChoiceNamesItAndListsTheDevices)
{
    const std::string message = errorFor("quadro");
    EXPECT_NE(message.find("'quadro'"), std::string::npos) << message;
    EXPECT_NE(message.find("0: NVIDIA GeForce RTX 4090"), std::string::npos) << message;
    EXPECT_NE(message.find("1: llvmpipe (LLVM 15.0.6, 256 bits)"), std::string::npos) << message;
    EXPECT_NE(message.find("2: AMD Radeon RX 7900 XTX (RADV NAVI31)"), std::string::npos) << message;
    EXPECT_NE(errorFor("7").find("'7'"), std::string::npos);
    EXPECT_NE(errorFor("gpu", {}).find("none"), std::string::npos);
    errorFor("");
}

TEST(DeviceChoice, ErrorIsBadInputNotAVulkanError)
{
    static_assert(!std::is_base_of_v<engine::VulkanError, DeviceChoiceError>);
    static_assert(std::is_base_of_v<std::invalid_argument, DeviceChoiceError>);
}

} // namespace
