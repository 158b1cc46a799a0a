#include <set>

#include <gtest/gtest.h>

#include "draw/light_upload.hpp"
#include "program/variant_program.hpp"
#include "reference/gbuffer.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

// Every GLSL file in shaders/ is compiled as part of some catalogue variant
// (so an orphaned or broken piece cannot hide), and every variant links.
TEST(Shaders, EveryFileCompilesInSomeVariant) {
    std::set<std::filesystem::path> compiled;
    for (const VariantSpec& v : lt::catalogue().variants()) {
        const ProgramCase c{.light_count = 2, .max_lights = light_capacity(v, lt::context().info().limits), .params = {}};
        const ProgramSources sources = variant_sources(v, lt::data(), c);
        ASSERT_NO_THROW(ShaderProgram program(sources)) << v.id;
        for (const auto* s : {&sources.vertex, &sources.fragment})
            for (const auto& f : s->files) compiled.insert(std::filesystem::weakly_canonical(f));
    }
    // The G-buffer pass of the float64 reference is the one program outside the catalogue.
    const Scene scene = build_scene(lt::catalogue().scene("perfragment"), {.width = 8, .height = 8});
    ASSERT_NO_THROW(render_gbuffer(lt::context(), scene, lt::data()));
    compiled.insert(std::filesystem::weakly_canonical(lt::data().shaders() / "gbuffer.frag"));
    // So is the viewer's presentation pass (bench/view/presenter.cpp, outside the library).
    ASSERT_NO_THROW(ShaderProgram present({assemble_source(lt::data().shaders(), "present.vert", {}, {}),
                                           assemble_source(lt::data().shaders(), "present.frag", {}, {})}));
    for (const char* stage : {"present.vert", "present.frag"})
        compiled.insert(std::filesystem::weakly_canonical(lt::data().shaders() / stage));
    // And the timer's calibration pass (measure/timer_calibration.cpp).
    ASSERT_NO_THROW(ShaderProgram calibration({assemble_source(lt::data().shaders(), "present.vert", {}, {}),
                                               assemble_source(lt::data().shaders(), "calibration.frag", {}, {})}));
    compiled.insert(std::filesystem::weakly_canonical(lt::data().shaders() / "calibration.frag"));
    for (const auto& entry : std::filesystem::recursive_directory_iterator(lt::data().shaders())) {
        const auto ext = entry.path().extension();
        if (ext != ".glsl" && ext != ".vert" && ext != ".frag") continue;
        EXPECT_TRUE(compiled.contains(std::filesystem::weakly_canonical(entry.path())))
            << entry.path() << " is not compiled by any variant";
    }
}
