// The device walk's decisions, from what drivers report: no GPU is here, so
// the choices are tested on the facts a driver would give, and the one real
// device (llvmpipe) for what this machine shows.
#include <filesystem>

#include <gtest/gtest.h>

#include "gl/context.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
using namespace litbench;

TEST(DeviceChoice, HardwareIsTriedBeforeSoftwareInEglOrder) {
    // NVIDIA's device, Mesa's software device, then a DRM render node.
    EXPECT_EQ(device_try_order({false, true, false}), (std::vector<int>{0, 2, 1}));
    EXPECT_EQ(device_try_order({true, false}), (std::vector<int>{1, 0})) << "llvmpipe enumerated first is not chosen first";
    EXPECT_EQ(device_try_order({true}), (std::vector<int>{0}));
    EXPECT_TRUE(device_try_order({}).empty());
}

TEST(DeviceChoice, SoftwareRenderersAreRecognised) {
    EXPECT_TRUE(is_software_renderer("EGL_MESA_device_software EGL_EXT_device_drm", "anything"));
    EXPECT_TRUE(is_software_renderer("", "llvmpipe (LLVM 15.0.6, 256 bits)")) << "surfaceless: no device extensions";
    EXPECT_TRUE(is_software_renderer("", "softpipe"));
    EXPECT_TRUE(is_software_renderer("", "Google SwiftShader"));
    EXPECT_FALSE(is_software_renderer("EGL_EXT_device_drm EGL_NV_device_cuda", "NVIDIA H100 80GB HBM3/PCIe/SSE2"));
    EXPECT_FALSE(is_software_renderer("EGL_EXT_device_drm", "AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)"));
    EXPECT_FALSE(is_software_renderer("EGL_MESA_device_softwarex", "Mesa Intel(R) UHD Graphics 770")) << "whole words only";
}

TEST(DeviceChoice, MeasuringOnSoftwareIsAWarningNamingTheRenderer) {
    GlInfo gpu{.platform = "device", .device_name = "/dev/dri/renderD128", .device_extensions = "EGL_EXT_device_drm",
               .renderer = "NVIDIA H100 80GB HBM3/PCIe/SSE2"};
    EXPECT_EQ(software_renderer_warning(gpu), "");
    GlInfo cpu = gpu;
    cpu.device_extensions = "EGL_MESA_device_software";
    cpu.renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
    const std::string warning = software_renderer_warning(cpu);
    EXPECT_EQ(warning.rfind("WARNING: measuring on a software renderer (llvmpipe (LLVM 15.0.6, 256 bits)", 0), 0u) << warning;
    EXPECT_NE(warning.find("EGL vendor library"), std::string::npos) << "says what a missing NVIDIA EGL library looks like";
}

// Issue 28, risk 5: an NVIDIA device that failed and llvmpipe that worked
// used to leave no trace of the failure; --require-hardware refuses it,
// naming what was taken and every device passed over with its reason.
TEST(DeviceChoice, RequiringHardwareOnSoftwareNamesEveryDeviceAndItsReason) {
    GlInfo cpu{.platform = "device", .device_name = "software", .device_extensions = "EGL_MESA_device_software",
               .renderer = "llvmpipe (LLVM 15.0.6, 256 bits)"};
    cpu.passed_over = {"device 0 (/dev/dri/renderD128): eglInitialize failed (EGL error 0x3001)",
                       "device 2 (/dev/dri/renderD129): no OpenGL 4.3+ core context on this device; it offers OpenGL 3.3"};
    const std::string refusal = hardware_refusal(cpu);
    EXPECT_NE(refusal.find("took device 'software' (llvmpipe (LLVM 15.0.6, 256 bits)), a software renderer"), std::string::npos) << refusal;
    for (const std::string& p : cpu.passed_over) EXPECT_NE(refusal.find("passed over " + p), std::string::npos) << refusal;
    cpu.passed_over.clear();
    EXPECT_NE(hardware_refusal(cpu).find("no other EGL device was tried"), std::string::npos) << hardware_refusal(cpu);
    GlInfo gpu = cpu;
    gpu.device_extensions = "EGL_EXT_device_drm", gpu.renderer = "NVIDIA H100 80GB HBM3/PCIe/SSE2";
    EXPECT_EQ(hardware_refusal(gpu), "");
}

TEST(DeviceChoice, RunRequiringHardwareExitsOneOnASoftwareRenderer) {
    const GlInfo& info = lt::context().info();
    if (!is_software_renderer(info.device_extensions, info.renderer)) GTEST_SKIP() << "a hardware GPU: " << info.renderer;
    const auto out = lt::temporary_folder("require-hardware");
    const auto r = lt::run_litbench("run --require-hardware --filter blinn --no-chart --cache '' --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("--require-hardware: no hardware GPU"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(info.renderer), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out / "results.json")) << "nothing measured";
}

TEST(DeviceChoice, ThisMachinesDeviceIsLlvmpipeAndSaysSo) {
    const GlInfo& info = lt::context().info();
    if (info.renderer.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "expects llvmpipe; this driver is " << info.renderer;
    EXPECT_TRUE(is_software_renderer(info.device_extensions, info.renderer));
    EXPECT_FALSE(software_renderer_warning(info).empty());
}

TEST(DeviceChoice, ListingDevicesReleasesWhatItProbesAndKeepsTheCurrentContext) {
    GlContext& context = lt::context();
    const auto first = GlContext::list_devices();
    const auto again = GlContext::list_devices();
    ASSERT_EQ(first.size(), again.size());
    for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].renderer, again[i].renderer) << "a released device probes again";
    // The shared context is still current and usable after the probes.
    EXPECT_NO_THROW(context.make_current());
    EXPECT_NO_THROW(context.throw_pending_errors("after listing devices"));
}
