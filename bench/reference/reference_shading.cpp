#include "reference/reference_shading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>
#include <glm/glm.hpp>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace litbench {
namespace {

using glm::dvec3;

// One term of a piece's `litbench-reference` line: sets its field, or
// answers false for a formula the reference does not implement.
struct Term {
    const char* key;
    bool (*set)(ReferenceModel& model, std::string_view formula);
};

template <auto Field, auto& Names>
bool set_term(ReferenceModel& model, std::string_view formula) {
    const auto value = value_named(Names, formula);
    if (value) model.*Field = *value;
    return value.has_value();
}

const Term terms[] = {
    {"model", set_term<&ReferenceModel::model, shading_model_names>},
    {"spot", set_term<&ReferenceModel::spot, spot_edge_names>},
    {"specular", set_term<&ReferenceModel::specular, specular_model_names>},
    {"attenuation", set_term<&ReferenceModel::attenuation, attenuation_names>},
    {"fog", set_term<&ReferenceModel::fog, fog_model_names>},
    {"sides", set_term<&ReferenceModel::sides, shaded_sides_names>},
};

// The define that sets model=toon's band count.
constexpr std::string_view toon_levels_define = "TOON_LEVELS";

void apply_terms(const AssembledSource& source, ReferenceModel& model) {
    for (const auto& [key, value] : source.reference_terms) {
        // By value: clang before 16 cannot capture a structured binding (the fuzz and sanitizer builds use clang 14).
        const auto term = std::ranges::find_if(terms, [&, wanted = key](const Term& t) { return wanted == t.key; });
        if (term == std::end(terms))
            throw InputError(fmt::format("{}: unknown litbench-reference term '{}'", source.files.front().string(), key));
        if (!term->set(model, value))
            throw InputError(fmt::format("{}: the reference has no {} formula '{}'", source.files.front().string(), key, value));
    }
}

dvec3 d3(const glm::vec3& v) { return dvec3(v); }

// A zero vector (a light on the surface, the view opposite the light) has no
// direction: it stays zero, so the terms that need it vanish.
dvec3 unit_or_zero(const dvec3& v) { return glm::dot(v, v) > 0 ? glm::normalize(v) : dvec3(0); }

double specular_term(const ReferenceModel& m, const dvec3& s, const dvec3& n, const dvec3& v, double shininess) {
    if (m.specular == SpecularModel::phong) {
        const dvec3 r = -s + 2.0 * glm::dot(s, n) * n;
        return std::pow(std::max(glm::dot(r, v), 0.0), shininess);
    }
    const dvec3 h = unit_or_zero(v + s);
    return std::pow(std::max(glm::dot(h, n), 0.0), m.specular == SpecularModel::blinn4 ? 4.0 * shininess : shininess);
}

double attenuation(const ReferenceModel& m, const EyeLight& light, const dvec3& p) {
    // model=scene attenuates whatever the scene's lights say, (1, 0, 0) being exactly 1.
    if ((m.attenuation == Attenuation::none && m.model != ShadingModel::scene) || light.position.w == 0) return 1;
    const double d = glm::length(dvec3(light.position) - p);
    const dvec3 k = d3(light.attenuation);
    const double falloff = 1.0 / (k.x + k.y * d + k.z * d * d);
    if (m.attenuation != Attenuation::windowed) return falloff;
    const double x = d / light.range;
    const double window = std::clamp(1 - x * x * x * x, 0.0, 1.0);
    return falloff * window * window;
}

// Angular scale of a spot, and whether the fragment is inside the hard cone.
double spot_scale(const ReferenceModel& m, const EyeLight& light, const dvec3& s, bool& lit) {
    const double cos_angle = glm::dot(-s, glm::normalize(d3(light.spot_direction)));
    if (m.spot == SpotEdge::hard) {
        lit = std::acos(std::clamp(cos_angle, -1.0, 1.0)) < static_cast<double>(light.spot_cutoff_rad);
        return lit ? std::pow(std::max(cos_angle, 0.0), static_cast<double>(light.spot_exponent)) : 0.0;
    }
    lit = true;
    const double outer = light.spot_cos_cutoff, inner = light.spot_cos_inner;
    // No ramp when the inner cone is the outer one: the edge is hard.
    const double edge = inner > outer ? std::clamp((cos_angle - outer) / (inner - outer), 0.0, 1.0) : cos_angle > outer ? 1.0 : 0.0;
    return edge * std::pow(std::max(cos_angle, 0.0), static_cast<double>(light.spot_exponent));
}

dvec3 shade(const ReferenceModel& m, const Scene& scene, const Material& mat, const dvec3& p, const dvec3& n) {
    const dvec3 v = glm::normalize(-p);
    dvec3 color(0);
    for (const EyeLight& light : scene.lights) {
        const dvec3 s = unit_or_zero(dvec3(light.position) - p * static_cast<double>(light.position.w));
        const double s_dot_n = std::max(glm::dot(s, n), 0.0);
        const dvec3 ambient = d3(light.la) * d3(mat.ka);
        const double falloff = attenuation(m, light, p);
        if (m.model == ShadingModel::toon) {
            // `levels` bands: sDotN = 1 exactly belongs to the top band, not to a (levels+1)-th.
            const double bands = std::min(std::floor(s_dot_n * m.toon_levels), m.toon_levels - 1.0) / m.toon_levels;
            color += ambient + falloff * d3(light.ld) * (d3(mat.kd) * bands);
            continue;
        }
        bool lit = true;
        const bool coned = m.model == ShadingModel::spot || (m.model == ShadingModel::scene && light.kind == LightKind::spot);
        const double scale = coned ? spot_scale(m, light, s, lit) : 1.0;
        const dvec3 diffuse = lit ? d3(mat.kd) * s_dot_n : dvec3(0);
        const dvec3 spec = lit && s_dot_n > 0 ? d3(mat.ks) * specular_term(m, s, n, v, mat.shininess) : dvec3(0);
        color += ambient + scale * falloff * (d3(light.ld) * diffuse + d3(light.ls) * spec);
    }
    return color;
}

dvec3 apply_fog(const ReferenceModel& m, const FogSpec& fog, const dvec3& color, const dvec3& p) {
    if (m.fog == FogModel::none || (m.fog == FogModel::scene && !fog.enabled)) return color;
    double f = 0;
    if (m.fog == FogModel::linear_z || m.fog == FogModel::linear_radial || m.fog == FogModel::scene) {
        const double dist = m.fog == FogModel::linear_radial ? glm::length(p) : std::abs(p.z);
        const double max = fog.max_dist, span = max - double(fog.min_dist);
        // MinDist >= MaxDist leaves no ramp: a hard step after MaxDist (a
        // fragment at MinDist stays clear, as it does whenever MinDist < MaxDist).
        f = span > 0 ? std::clamp((max - dist) / span, 0.0, 1.0) : dist <= max ? 1.0 : 0.0;
    } else {
        const double dd = double(fog.density) * glm::length(p);
        f = m.fog == FogModel::exp ? std::exp(-dd) : std::exp(-dd * dd);
    }
    return d3(fog.color) * (1 - f) + color * f;
}

void shade_pixels(const GBuffer& g, const Scene& scene, const ReferenceModel& model, std::size_t begin, std::size_t end,
                  ReferenceImage& out);

}  // namespace

std::string ReferenceModel::key() const {
    return fmt::format("{}/{}/{}/{}/{}/{}/{}", name_of(shading_model_names, model), name_of(spot_edge_names, spot),
                       name_of(specular_model_names, specular), name_of(attenuation_names, attenuation),
                       name_of(fog_model_names, fog), name_of(shaded_sides_names, sides), toon_levels);
}

ReferenceModel reference_model(const ProgramSources& sources, const Defines& defines) {
    ReferenceModel model;
    apply_terms(sources.vertex, model);
    apply_terms(sources.fragment, model);
    for (const auto& [name, value] : defines)
        if (name == toon_levels_define) model.toon_levels = std::stoi(value);
    return model;
}

ReferenceImage reference_image(const GBuffer& g, const Scene& scene, const ReferenceModel& model) {
    ReferenceImage out{g.width, g.height, std::vector<double>(static_cast<std::size_t>(g.width) * g.height * 3)};
    const std::size_t pixels = static_cast<std::size_t>(g.width) * g.height;
    // Pixels are independent: split them over the cores (many lights at 800x600 is tens of millions of evaluations).
    const std::size_t chunks = 64;  // many more than cores, so an unlucky chunk does not hold the rest up
    run_in_parallel(chunks, [&](std::size_t k) { shade_pixels(g, scene, model, k * pixels / chunks, (k + 1) * pixels / chunks, out); });
    return out;
}

namespace {

void shade_pixels(const GBuffer& g, const Scene& scene, const ReferenceModel& model, std::size_t begin, std::size_t end,
                  ReferenceImage& out) {
    const dvec3 clear = d3(scene.spec.clear_color);
    for (std::size_t i = begin; i < end; ++i) {
        dvec3 c = clear;
        if (g.covered(i)) {
            const dvec3 p(g.position[i * 4], g.position[i * 4 + 1], g.position[i * 4 + 2]);
            // A zero normal (a degenerate mesh) has no direction: only ambient light reaches it.
            const dvec3 raw(g.normal[i * 4], g.normal[i * 4 + 1], g.normal[i * 4 + 2]);
            const bool flip = model.sides == ShadedSides::two && g.normal[i * 4 + 3] < 0;
            const dvec3 n = (flip ? -1.0 : 1.0) * unit_or_zero(raw);
            const auto& mesh = scene.meshes[static_cast<std::size_t>(g.position[i * 4 + 3])];
            c = apply_fog(model, scene.spec.fog, shade(model, scene, mesh.material, p, n), p);
        }
        for (int k = 0; k < 3; ++k) out.rgb[i * 3 + static_cast<std::size_t>(k)] = c[k];
    }
}

}  // namespace

Image to_image(const ReferenceImage& reference) {
    Image image{reference.width, reference.height, 4,
                std::vector<float>(static_cast<std::size_t>(reference.width) * reference.height * 4, 1.0f)};
    for (std::size_t i = 0; i < reference.rgb.size(); ++i) image.pixels[i / 3 * 4 + i % 3] = static_cast<float>(reference.rgb[i]);
    return image;
}

ReferenceError reference_error(const Image& image, const ReferenceImage& reference) {
    if (image.width != reference.width || image.height != reference.height)
        throw InputError(fmt::format("image {}x{} against a {}x{} reference", image.width, image.height, reference.width,
                                     reference.height));
    ReferenceError e;
    std::vector<double> errors;
    errors.reserve(reference.rgb.size());
    double sum = 0, sum_sq = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double value = image.at(x, y, c);
                const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 3 + static_cast<std::size_t>(c);
                double err = std::abs(value - reference.rgb[i]);
                if (!std::isfinite(value)) ++e.nonfinite, err = std::numeric_limits<double>::infinity();
                if (err > e.max_abs || e.max_x < 0) e.max_abs = err, e.max_x = x, e.max_y = y;
                sum += err;
                sum_sq += err * err;
                errors.push_back(err);
            }
    const double n = static_cast<double>(errors.size());
    e.mean_abs = sum / n;
    e.rms = std::sqrt(sum_sq / n);
    e.psnr_db = e.rms > 0 ? -20 * std::log10(e.rms) : std::numeric_limits<double>::infinity();
    const auto p99 = errors.begin() + static_cast<std::ptrdiff_t>(0.99 * (n - 1));
    std::nth_element(errors.begin(), p99, errors.end());
    e.p99_abs = *p99;
    return e;
}

}  // namespace litbench
