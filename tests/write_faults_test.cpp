// A write that fails half-way leaves the earlier file as it was and says why;
// missing and unwritable image files are named with the reason.
#include <fstream>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/folder_lock.hpp"
#include "image/image.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
namespace lt = litbench::testing;
using namespace litbench;

namespace {

// Hidden files an atomic write would leave behind; the folder's lock is none.
std::vector<fs::path> hidden_files(const fs::path& folder) {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name.starts_with(".") && name != results_lock_file) out.push_back(entry.path());
    }
    return out;
}

}  // namespace

TEST(WriteFaults, AFailedWriteKeepsTheEarlierFileAndLeavesNoTemporary) {
    const fs::path folder = lt::temporary_folder("atomic");
    write_atomically(folder / "results.json", [](const fs::path& t) { std::ofstream(t) << "earlier"; });
    EXPECT_THROW(write_atomically(folder / "results.json",
                                  [](const fs::path& t) {
                                      std::ofstream(t) << "half of the new";
                                      throw InputError("injected: the disk is full");
                                  }),
                 InputError);
    EXPECT_EQ(lt::read_text(folder / "results.json"), "earlier");
    EXPECT_TRUE(hidden_files(folder).empty());
}

// A real write failing in the kernel: RLIMIT_FSIZE makes every write past 8
// KiB fail with EFBIG, as a full file system fails with ENOSPC, and no root
// or mount is needed. SIGXFSZ is ignored so that the write returns the error.
TEST(WriteFaults, MergeIntoAFolderOnAFullDiskExitsNonZeroAndKeepsTheEarlierResults) {
    const fs::path out = lt::temporary_folder("full-disk");
    const fs::path small_run = fs::path(LITBENCH_TEST_DATA) / "small-run";
    ASSERT_GT(fs::file_size(small_run / "results.json"), 8u * 1024) << "the new results must not fit under the limit";
    ASSERT_EQ(lt::run_litbench("merge " + small_run.string() + " -o " + out.string()).exit_code, 0);
    const std::string earlier = lt::read_text(out / "results.json");
    fs::remove(out / "results.json");
    std::ofstream(out / "results.json") << earlier.substr(0, 2000);  // an earlier, smaller run
    const std::string small = lt::read_text(out / "results.json");
    const auto result = lt::run_shell(fmt::format("trap '' XFSZ; ulimit -f 8; exec {} merge {} -o {}", LITBENCH_EXE, small_run.string(),
                                                  out.string()));
    EXPECT_NE(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("results.json: cannot write"), std::string::npos) << result.output;
    EXPECT_EQ(lt::read_text(out / "results.json"), small) << "the earlier results.json is intact";
    EXPECT_TRUE(hidden_files(out).empty()) << "no temporary left behind";
}

TEST(WriteFaults, DiffNamesAMissingImageFile) {
    const fs::path folder = lt::temporary_folder("diff-missing");
    write_image(folder / "a.exr", Image{.width = 2, .height = 2, .channels = 4, .pixels = std::vector<float>(16, 0.5f)});
    const auto result = lt::run_litbench("diff " + (folder / "a.exr").string() + " " + (folder / "missing.exr").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find((folder / "missing.exr").string() + ": no such image file"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("unknown variant"), std::string::npos) << result.output;
}

TEST(WriteFaults, AnUnknownImageExtensionNamesTheFormats) {
    const fs::path folder = lt::temporary_folder("image-format");
    const Image image{.width = 2, .height = 2, .channels = 4, .pixels = std::vector<float>(16, 0.5f)};
    try {
        write_image(folder / "out.xyz", image);
        FAIL() << "wrote an .xyz";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("out.xyz: no image format writes '.xyz'; use .exr (float) or .png (8-bit sRGB)"), std::string::npos) << what;
        EXPECT_NE(what.find("openexr:exr"), std::string::npos) << "OpenImageIO's own list: " << what;
    }
    EXPECT_TRUE(fs::is_empty(folder));
    const auto result = lt::run_litbench("render --scene spot --size 16x12 -o " + (folder / "out.xyz").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("no image format writes '.xyz'"), std::string::npos) << result.output;
}
