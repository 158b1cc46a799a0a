// Every input in tests/fuzz/corpus/<target>/, seeds and every crash libFuzzer
// ever found, through the fuzz targets with the normal compiler: each is
// accepted or refused with an InputError, nothing else.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "fuzz/fuzz_targets.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> target_names() {
    std::vector<std::string> names;
    for (const auto& target : litbench::fuzz::targets()) names.emplace_back(target.name);
    return names;
}

class FuzzCorpus : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(FuzzCorpus, EveryInputIsAcceptedOrAnInputError) {
    const auto& targets = litbench::fuzz::targets();
    const auto target = std::ranges::find_if(targets, [&](const auto& t) { return t.name == GetParam(); });
    const fs::path folder = fs::path(LITBENCH_FUZZ_CORPUS) / GetParam();
    ASSERT_TRUE(fs::is_directory(folder)) << folder;
    std::size_t inputs = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in), {}};
        EXPECT_NO_THROW(target->run(bytes)) << entry.path();
        ++inputs;
    }
    EXPECT_GE(inputs, 3u) << "a seed corpus of a few inputs at least";
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus, ::testing::ValuesIn(target_names()),
                         [](const auto& info) { return info.param; });
