#include <algorithm>

#include <epoxy/gl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;

TEST(Context, OffersAtLeastGl43Core) {
    const auto& info = lt::context().info();
    EXPECT_GE(info.major * 10 + info.minor, 43);
    EXPECT_FALSE(info.renderer.empty());
    EXPECT_FALSE(info.glsl_version.empty());
    EXPECT_GT(info.limits.max_uniform_block_size, 0);
    EXPECT_GT(info.limits.max_shader_storage_block_size, 0);
    EXPECT_GT(info.timer_query_bits, 0) << "core GL 3.3+ has GL_TIME_ELAPSED";
}

TEST(Context, DevicesAreEnumerated) {
    const std::string renderer = lt::context().info().renderer;
    const auto devices = litbench::GlContext::list_devices();
    ASSERT_FALSE(devices.empty());
    EXPECT_FALSE(devices.front().renderer.empty()) << "device 0 should give a 4.3 context";
    // Probing leaves the context that was current usable.
    const auto* now = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    ASSERT_NE(now, nullptr);
    EXPECT_EQ(renderer, now);
    {
        litbench::GlContext second;  // another context on the same device, destroyed again
    }
    lt::context().make_current();
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    EXPECT_NO_THROW(lt::context().throw_pending_errors("after a second context came and went"));
}

TEST(Context, UnknownDeviceNameIsAnInputError) {
    EXPECT_THROW(litbench::GlContext({.device = "no-such-gpu-xyz"}), litbench::InputError);
    EXPECT_THROW(litbench::GlContext({.device = "99"}), litbench::InputError);
}

TEST(InfoCommand, NamesTheRendererInTextAndJson) {
    const std::string renderer = lt::context().info().renderer;
    const auto text = lt::run_litbench("info");
    ASSERT_EQ(text.exit_code, 0) << text.output;
    EXPECT_NE(text.output.find(renderer), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("GL_TIME_ELAPSED"), std::string::npos);

    const auto json = lt::run_litbench("info --json");
    ASSERT_EQ(json.exit_code, 0) << json.output;
    const auto parsed = nlohmann::json::parse(json.output);
    EXPECT_EQ(parsed["chosen"]["renderer"], renderer);
    EXPECT_GT(parsed["chosen"]["limits"]["max_uniform_block_size"].get<int>(), 0);
    EXPECT_TRUE(parsed["chosen"]["timer_query"].get<bool>());
    EXPECT_FALSE(parsed["devices"].empty());
}

TEST(InfoCommand, MissingDeviceExitsWithTwo) {
    const auto result = lt::run_litbench("--device no-such-gpu-xyz info");
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.output.find("no-such-gpu-xyz"), std::string::npos) << result.output;
}

TEST(Context, GlErrorsNameTheCallAndTheStage) {
    LITBENCH_EXPECTS_DRIVER("llvmpipe", "error text, which names the entry point (glBindBuffer)");
    auto& context = lt::context();
    glBindBuffer(GL_ARRAY_BUFFER, 987654321);  // never generated: GL_INVALID_OPERATION
    try {
        context.throw_pending_errors("a deliberate bad bind");
        FAIL() << "the bad bind was not reported";
    } catch (const litbench::DeviceError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("a deliberate bad bind"), std::string::npos) << what;
        EXPECT_NE(what.find("glBindBuffer"), std::string::npos) << what;
    }
}

TEST(InfoCommand, ContextBelowGl43IsAOneLineErrorWithExitTwo) {
    // Mesa caps what it offers when told to; any other driver ignores the variable.
    if (lt::context().info().vendor.find("Mesa") == std::string::npos) GTEST_SKIP() << "needs Mesa";
    const auto result = lt::run_litbench("info", "MESA_GL_VERSION_OVERRIDE=3.3 MESA_GLSL_VERSION_OVERRIDE=330");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("no OpenGL 4.3+ core context on this device; it offers OpenGL 3.3"), std::string::npos)
        << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
}
