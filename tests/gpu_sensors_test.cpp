// The GPU's clocks per visit, from sysfs trees as amdgpu and i915 lay them
// out (written here: no such device is on the build machine), nvbench's
// throttle rule, and energy per frame where the device counts energy.
#include <fstream>

#include <gtest/gtest.h>

#include "measure/gpu_sensors.hpp"
#include "run/calibration_facts.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
using namespace litbench;

namespace {

void write(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

}  // namespace

TEST(GpuSensors, AmdgpuClocksComeFromTheStarredDpmLevelAndHwmon) {
    const auto drm = lt::temporary_folder("sysfs-amd");
    write(drm / "card0" / "device" / "vendor", "0x8086\n");  // an integrated Intel GPU first
    write(drm / "card1" / "device" / "vendor", "0x1002\n");
    write(drm / "card1" / "device" / "pp_dpm_sclk", "0: 500Mhz\n1: 1200Mhz *\n2: 2482Mhz\n");
    write(drm / "card1" / "device" / "hwmon" / "hwmon3" / "temp1_input", "61000\n");
    write(drm / "card1" / "device" / "hwmon" / "hwmon3" / "power1_average", "212000000\n");
    write(drm / "card1-DP-1" / "device" / "vendor", "0x1002\n");  // a connector, not a card
    const auto sensor = open_gpu_sensor("AMD", "AMD Radeon RX 7900 XTX (radeonsi, navi31)", drm);
    ASSERT_TRUE(sensor);
    EXPECT_EQ(sensor->source(), "sysfs card1 (amdgpu)");
    const GpuReading r = sensor->read();
    EXPECT_EQ(r.clock_mhz, 1200);
    EXPECT_EQ(r.default_clock_mhz, 2482);
    EXPECT_DOUBLE_EQ(*r.temperature_c, 61);
    EXPECT_DOUBLE_EQ(*r.power_w, 212);
    EXPECT_FALSE(r.energy_j);
    EXPECT_TRUE(throttled(r)) << "1200 MHz is under 75% of 2482";
}

TEST(GpuSensors, I915ClocksAndEnergy) {
    const auto drm = lt::temporary_folder("sysfs-intel");
    write(drm / "card0" / "device" / "vendor", "0x8086\n");
    write(drm / "card0" / "gt_cur_freq_mhz", "1450\n");
    write(drm / "card0" / "gt_RP0_freq_mhz", "1550\n");
    write(drm / "card0" / "device" / "hwmon" / "hwmon1" / "energy1_input", "123456789\n");
    const auto sensor = open_gpu_sensor("Intel", "Mesa Intel(R) UHD Graphics 770 (ADL-S GT1)", drm);
    ASSERT_TRUE(sensor);
    const GpuReading r = sensor->read();
    EXPECT_EQ(r.clock_mhz, 1450);
    EXPECT_EQ(r.default_clock_mhz, 1550);
    EXPECT_NEAR(*r.energy_j, 123.456789, 1e-9);
    EXPECT_FALSE(throttled(r));
}

TEST(GpuSensors, NoSensorWhereNothingReports) {
    const auto drm = lt::temporary_folder("sysfs-none");
    write(drm / "card0" / "device" / "vendor", "0x1af4\n");  // a virtual display adapter
    EXPECT_FALSE(open_gpu_sensor("AMD", "AMD Radeon", drm));
    EXPECT_FALSE(open_gpu_sensor("Mesa/X.org", "llvmpipe (LLVM 15.0.6, 256 bits)", drm)) << "a software renderer has no GPU clock";
    EXPECT_FALSE(throttled({})) << "unknown clocks are not a throttle";
}

TEST(GpuSensors, AVisitIsThrottledWhenEitherReadingIsAndGetsEnergyPerFrame) {
    const GpuReading cool{.clock_mhz = 1900, .default_clock_mhz = 1980, .energy_j = 1000.0};
    GpuReading hot = cool;
    hot.clock_mhz = 1400, hot.energy_j = 1030.0;
    const VisitClocks v = visit_clocks("g", 1, cool, hot, 6000);
    EXPECT_TRUE(v.throttled);
    ASSERT_TRUE(v.energy_per_frame_j);
    EXPECT_DOUBLE_EQ(*v.energy_per_frame_j, 0.005);
    EXPECT_FALSE(visit_clocks("g", 0, cool, cool, 6000).throttled);
    CalibrationFacts facts;
    facts.visits = {v, visit_clocks("h", 0, cool, cool, 10)};
    EXPECT_EQ(throttled_groups(facts), std::vector<std::string>{"g"});
    EXPECT_EQ(to_json(facts)["visits"][0]["energy_per_frame_j"], 0.005);
}
