#pragma once
// One function per reader of hostile input. Each takes arbitrary bytes and
// must either accept them or throw litbench's InputError, which it swallows:
// anything else (another exception, a crash, a sanitizer report, a hang, an
// allocation past the budget) escapes. libFuzzer drives them for long runs
// (LITBENCH_FUZZ=ON); fuzz_corpus_test replays tests/fuzz/corpus/ through the
// same functions in every ctest run.
#include <string_view>
#include <vector>

namespace litbench::fuzz {

struct Target {
    const char* name;  // also the corpus folder: tests/fuzz/corpus/<name>/
    void (*run)(std::string_view input);
};

const std::vector<Target>& targets();

}  // namespace litbench::fuzz
