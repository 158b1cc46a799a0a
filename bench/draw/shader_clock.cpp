#include "draw/shader_clock.hpp"

#include <numeric>
#include <vector>

#include "gl/objects.hpp"

namespace litbench {
namespace {

constexpr GLuint clock_binding = 7;  // shader_clock.glsl's; the light storages use 0
constexpr std::size_t clock_slots = 1024;
constexpr const char* clock_marker = "LITBENCH_CLOCK_BEGIN";

}  // namespace

ProgramSources clock_instrumented(const ProgramSources& sources) {
    ProgramSources out = sources;
    // Right after #version, where an #extension must come before any code.
    std::string& text = out.fragment.text;
    text.insert(text.find('\n') + 1, "#extension GL_ARB_shader_clock : require\n#define LITBENCH_SHADER_CLOCK 1\n");
    return out;
}

std::optional<double> clocked_ticks_per_fragment(GlContext& context, const PreparedCase& prepared) {
    if (!context.info().has_extension_arb_shader_clock) return std::nullopt;
    if (prepared.sources.fragment.text.find(clock_marker) == std::string::npos) return std::nullopt;
    PreparedCase instrumented = prepared;
    instrumented.sources = clock_instrumented(prepared.sources);
    const CaseRenderer renderer(context, instrumented);
    const GlBuffer counters = generate<GlBuffer>(glGenBuffers);
    const std::vector<GLuint> zeros(2 * clock_slots, 0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counters.id());
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(zeros.size() * sizeof(GLuint)), zeros.data(), GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, clock_binding, counters.id());
    renderer.draw_batch(1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counters.id());  // drawing may have bound the light buffer there
    std::vector<GLuint> read(zeros.size());
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(read.size() * sizeof(GLuint)), read.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, clock_binding, 0);
    context.throw_pending_errors("the shader clock's instrumented frame");
    const auto middle = read.begin() + static_cast<std::ptrdiff_t>(clock_slots);
    const double ticks = std::accumulate(read.begin(), middle, 0.0), fragments = std::accumulate(middle, read.end(), 0.0);
    if (fragments == 0) return std::nullopt;
    return ticks / fragments;
}

}  // namespace litbench
