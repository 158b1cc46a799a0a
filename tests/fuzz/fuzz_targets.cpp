#include "fuzz/fuzz_targets.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "draw/case_budget.hpp"
#include "results/run_results.hpp"
#include "scene/mesh.hpp"
#include "shipped_data.hpp"
#include "spec/catalogue.hpp"
#include "spec/stress_case.hpp"
#include "sweep/shard.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_arguments.hpp"

namespace litbench::fuzz {
namespace {

namespace fs = std::filesystem;

using testing::catalogue;
using testing::data;

// The readers take files: the input goes to one in a folder of this process's own.
fs::path input_file(std::string_view input, const char* name) {
    static const fs::path folder = fs::temp_directory_path() / ("litbench-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    const fs::path file = folder / name;
    std::ofstream(file, std::ios::binary | std::ios::trunc).write(input.data(), static_cast<std::streamsize>(input.size()));
    return file;
}

// Like llvmpipe's, with a small memory budget: a scene the estimate lets
// through is built, so an estimate below the truth shows as an allocation
// past libFuzzer's -malloc_limit_mb.
GlLimits fuzz_limits() {
    return {.max_uniform_components_fragment = 16384, .max_uniform_components_vertex = 16384,
            .max_uniform_block_size = 65536, .max_shader_storage_block_size = 1 << 27, .max_texture_size = 16384,
            .max_renderbuffer_size = 16384, .max_fragment_uniform_blocks = 14, .max_fragment_storage_blocks = 16,
            .memory_budget_bytes = 64u << 20};
}

void build_within_budget(const SceneSpec& spec) {
    // OBJ shapes name files; reading whatever a fuzzed path points at is no test of the reader.
    for (const MeshSpec& m : spec.meshes)
        if (m.shape.kind == ShapeKind::obj) return;
    const SceneOptions options{.width = 16, .height = 16};
    require_within_budget(spec, options, fuzz_limits());
    (void)build_scene(spec, options);
}

void scene(std::string_view input) { build_within_budget(load_scene(input_file(input, "scene.toml"))); }

void variant(std::string_view input) {
    const fs::path file = input_file(input, "variant.toml");
    (void)load_variant(file, file.parent_path(), data().shaders());
}

void stress_case(std::string_view input) {
    build_within_budget(load_stress_case(input_file(input, "case.toml"), catalogue()).scene);
}

void obj(std::string_view input) { (void)parse_obj(std::string(input), "fuzz.obj"); }

void results(std::string_view input) { (void)read_results(input_file(input, "results.json")); }

void axis(std::string_view input) {
    std::map<std::string, std::vector<std::string>> axes;
    add_axis_argument(std::string(input), axes);
    RenderCase c;
    for (const auto& [name, values] : axes)
        for (const std::string& value : values) apply_axis_value(c, name, value, "--axis " + name);
}

void set(std::string_view input) {
    const auto [name, value] = assignment_argument(std::string(input));
    RenderCase c;
    apply_axis_value(c, name, value, "--set " + name);
}

void size(std::string_view input) { (void)size_argument(std::string(input)); }

void shard(std::string_view input) { (void)parse_shard(std::string(input)); }

template <void (*reader)(std::string_view)>
void refusing_only_with_input_error(std::string_view input) {
    try {
        reader(input);
    } catch (const InputError&) {
        // The one accepted way to refuse.
    }
}

}  // namespace

const std::vector<Target>& targets() {
    static const std::vector<Target> all = {
        {"scene", refusing_only_with_input_error<scene>},   {"variant", refusing_only_with_input_error<variant>},
        {"stress", refusing_only_with_input_error<stress_case>}, {"obj", refusing_only_with_input_error<obj>},
        {"results", refusing_only_with_input_error<results>}, {"axis", refusing_only_with_input_error<axis>},
        {"set", refusing_only_with_input_error<set>},       {"size", refusing_only_with_input_error<size>},
        {"shard", refusing_only_with_input_error<shard>},
    };
    return all;
}

}  // namespace litbench::fuzz
