// Two runs at once, hostile environments and bad options: `run` refuses or
// waits before it loses or spoils anything.
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <regex>
#include <thread>

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "core/error.hpp"
#include "core/folder_lock.hpp"
#include "draw/light_upload.hpp"
#include "results/run_results.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
namespace lt = litbench::testing;
using namespace litbench;

namespace {

const std::string tiny_run = "run --filter '^spot/cos@' --size 32x24 --cpu-min-time 0.01 --timeout 0.3 --min-samples 6 "
                             "--no-chart --no-reference --cache '' --out ";

}  // namespace

TEST(FileLock, OneHolderAtATimeAndTheHolderIsNamed) {
    const fs::path file = lt::temporary_folder("lock") / "x.lock";
    auto first = FileLock::acquire(file, false);
    ASSERT_TRUE(first);
    EXPECT_EQ(FileLock::holder(file), ::getpid());
    EXPECT_FALSE(FileLock::acquire(file, false)) << "flock conflicts between open files, in one process too";
    FileLock moved = std::move(*first);
    first.reset();
    EXPECT_FALSE(FileLock::acquire(file, false)) << "a moved-from lock releases nothing";
    { FileLock gone = std::move(moved); }
    EXPECT_TRUE(FileLock::acquire(file, false)) << "destroying the holder releases it";
}

// Found as a second user: root's device lock in /tmp, mode 0644, made every
// other user's run exit 2 ("cannot open lock file: Permission denied").
TEST(FileLock, TheLockFileIsWritableByEveryUserWhateverTheUmask) {
    const fs::path file = lt::temporary_folder("lock-mode") / "device.lock";
    const mode_t old = ::umask(022);
    { ASSERT_TRUE(FileLock::acquire(file, false)); }
    ::umask(old);
    EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::group_write | fs::perms::others_read |
                  fs::perms::others_write);
    fs::permissions(file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);  // as an older litbench left it
    EXPECT_TRUE(FileLock::acquire(file, false)) << "a read-only lock file still locks (root reads it anyway; users by flock on O_RDONLY)";
}

TEST(FileLock, ABusyResultsFolderIsAnInputErrorNamingThePid) {
    const fs::path folder = lt::temporary_folder("lock-folder");
    const FileLock held = lock_results_folder(folder, false);
    try {
        (void)lock_results_folder(folder, false);
        FAIL() << "locked twice";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fmt::format("another litbench run (pid {}) is writing results into {}", ::getpid(),
                                                         folder.string())),
                  std::string::npos)
            << e.what();
    }
}

TEST(RunSafety, ASecondRunIntoTheSameFolderExitsTwoAndLosesNothing) {
    const fs::path out = lt::temporary_folder("run-locked");
    std::ofstream(out / "results.json") << "{\"benchmarks\": []}\n";
    const FileLock held = lock_results_folder(out, false);  // the "first run", this test process
    const auto result = lt::run_litbench(tiny_run + out.string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find(fmt::format("another litbench run (pid {})", ::getpid())), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("--wait"), std::string::npos) << result.output;
    EXPECT_EQ(lt::read_text(out / "results.json"), "{\"benchmarks\": []}\n") << "the first run's results are untouched";
}

// merge and stress --out take the same folder lock as run: the second writer
// exits 2 naming the first, before it writes anything.
TEST(RunSafety, MergeAndStressIntoAFolderInUseExitTwoAndLoseNothing) {
    const fs::path out = lt::temporary_folder("writers-locked");
    const std::string earlier = "{\"benchmarks\": []}\n";
    std::ofstream(out / "results.json") << earlier;
    std::ofstream(out / "stress.json") << earlier;
    const FileLock held = lock_results_folder(out, false);
    const fs::path small_run = fs::path(LITBENCH_TEST_DATA) / "small-run";
    for (const std::string& command : {"merge " + small_run.string() + " -o " + out.string(),
                                       "stress --filter '^spot/cos$' --cases '^spot-cutoff-0$' --out " + out.string()}) {
        const auto result = lt::run_litbench(command);
        EXPECT_EQ(result.exit_code, 2) << command << "\n" << result.output;
        EXPECT_NE(result.output.find(fmt::format("another litbench run (pid {})", ::getpid())), std::string::npos) << result.output;
    }
    EXPECT_EQ(lt::read_text(out / "results.json"), earlier);
    EXPECT_EQ(lt::read_text(out / "stress.json"), earlier);
}

namespace {

// Runs `litbench run` in the background while this process holds `held`,
// and releases it once the run has said it waits: the run must then finish.
std::string run_waiting_for(std::optional<FileLock>& held, const std::string& arguments, const fs::path& log) {
    lt::CommandResult result{};
    std::thread run([&] { result = lt::run_shell(fmt::format("{} {} > {} 2>&1", LITBENCH_EXE, arguments, log.string())); });
    // Bounded, so that a run that never waits fails the test instead of hanging it.
    for (int i = 0; i < 3000 && lt::read_text(log).find("waiting for it") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    held.reset();
    run.join();
    return fmt::format("exit={}\n{}", result.exit_code, lt::read_text(log));
}

}  // namespace

TEST(RunSafety, WaitWaitsForTheFolder) {
    const fs::path out = lt::temporary_folder("run-wait");
    std::optional<FileLock> held = lock_results_folder(out, false);
    const std::string output = run_waiting_for(held, tiny_run + out.string() + " --wait", lt::temporary_folder("run-wait-log") / "run.log");
    EXPECT_EQ(output.rfind("exit=0\n", 0), 0u) << output;
    EXPECT_NE(output.find(fmt::format("another litbench run (pid {}) is writing results into {}; waiting for it", ::getpid(),
                                      out.string())),
              std::string::npos)
        << output;
    EXPECT_EQ(read_results(out).cases.size(), 1u);
}

TEST(RunSafety, AnotherRunMeasuringOnTheDeviceIsWaitedForAndSaid) {
    const fs::path out = lt::temporary_folder("run-device");
    const GlInfo& info = lt::context().info();
    std::optional<FileLock> held = lock_device(info.renderer + " on " + info.device_name);
    const std::string output = run_waiting_for(held, tiny_run + out.string(), lt::temporary_folder("run-device-log") / "run.log");
    EXPECT_EQ(output.rfind("exit=0\n", 0), 0u) << output;
    EXPECT_NE(output.find(fmt::format("another litbench run (pid {}) is measuring on {} on {}", ::getpid(), info.renderer,
                                      info.device_name)),
              std::string::npos)
        << output;
}

TEST(RunSafety, OptionsAreCheckedBeforeAnyWork) {
    const fs::path out = lt::temporary_folder("run-options");
    for (const auto& [option, message] : std::vector<std::pair<std::string, std::string>>{
             {"--timeout nan", "--timeout must be a positive number, got nan"},
             {"--max-noise -0.1", "--max-noise must be a positive number"},
             {"--cpu-min-time inf", "--cpu-min-time must be a positive number, got inf"},
             {"--size 0x5", "--size '0x5': expected WIDTHxHEIGHT with positive sides"},
             {"--shard 3/2", "shard '3/2'"}}) {
        const auto result = lt::run_litbench("run --filter '^spot/cos@' --no-chart --cache '' --out " + (out / "r").string() + " " + option);
        EXPECT_EQ(result.exit_code, 2) << option << "\n" << result.output;
        EXPECT_NE(result.output.find(message), std::string::npos) << option << "\n" << result.output;
        EXPECT_EQ(result.output.find("[0/"), std::string::npos) << "no progress line before the refusal:\n" << result.output;
    }
    EXPECT_FALSE(fs::exists(out / "r" / "results.json"));
}

// Google Benchmark reads BENCHMARK_* variables when its flags are left at
// their defaults; litbench passes every setting it relies on explicitly.
TEST(RunSafety, BenchmarkEnvironmentVariablesDoNotChangeARun) {
    const fs::path out = lt::temporary_folder("run-environment");
    const auto result = lt::run_litbench(tiny_run + out.string(),
                                         "BENCHMARK_FILTER=nothing-matches BENCHMARK_MIN_TIME=100 BENCHMARK_REPETITIONS=7 "
                                         "BENCHMARK_FORMAT=csv BENCHMARK_OUT=/dev/full BENCHMARK_LIST_TESTS=true");
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const RunResults results = read_results(out);
    ASSERT_EQ(results.cases.size(), 1u);
    EXPECT_GT(results.cases[0].cpu_iterations, 0);
}

TEST(RunSafety, ResultsSayWhichRendererAndLightArraySizeTheyHad) {
    const fs::path out = lt::temporary_folder("run-context");
    const auto result = lt::run_litbench(tiny_run + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const RunResults results = read_results(out);
    const GlInfo& info = lt::context().info();
    EXPECT_EQ(results.context.light_array_vec4s, light_array_vec4s(info.limits));
    const bool software = is_software_renderer(info.device_extensions, info.renderer);
    EXPECT_EQ(results.context.software_renderer, software);
    EXPECT_EQ(result.output.find("WARNING: measuring on a software renderer") != std::string::npos, software) << result.output;
}
