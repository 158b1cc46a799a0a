#pragma once
// A stress case as its TOML file under variants/stress/ declares it: a base
// scene with some of its values changed ([overrides] deep-merges into the
// scene's TOML, [replace] swaps whole keys, so every key is validated exactly
// as in a scene file), the size it renders at, parameter
// values for the variants that declare them, the float error the input
// allows, and which variants it must catch or must find robust.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "spec/catalogue.hpp"

namespace litbench {

struct StressCase {
    std::string name;  // the file stem
    std::filesystem::path file;
    std::string description;
    std::string base_scene;
    SceneSpec scene;  // the base scene with the overrides applied
    int width = 321, height = 241;  // odd: a pixel centre sits on the view axis
    std::map<std::string, double> params;  // for variants that declare them; others run without
    // light_count = "max": each variant at its light capacity, at most this many.
    std::optional<int> max_light_count;
    // The error float arithmetic is allowed on this input; by default that of
    // identical variants, with cone and band edges a pixel apart allowed.
    Tolerance tolerance{.edge_fraction = 0.001};
    std::vector<std::string> catches;    // unguarded variants this case must find not robust
    std::vector<std::string> holds;      // variants that must stay robust on it
};

StressCase load_stress_case(const std::filesystem::path& file, const Catalogue& catalogue);

// variants/stress/*.toml, sorted by name.
std::vector<StressCase> load_stress_cases(const DataPaths& paths, const Catalogue& catalogue);

}  // namespace litbench
