#include "stress/stress_suite.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <regex>

#include <fmt/core.h>

#include "compare/evidence.hpp"
#include "compare/image_diff.hpp"
#include "core/file_stem.hpp"
#include "core/filter_pattern.hpp"
#include "draw/light_upload.hpp"
#include "draw/render_case.hpp"
#include "reference/reference_cache.hpp"

namespace litbench {
namespace {

void next_ulp(glm::vec4& v) {
    for (int i = 0; i < 3; ++i) v[i] = std::nextafter(v[i], std::numeric_limits<float>::infinity());
}

bool named_in(const std::vector<std::string>& ids, const std::string& id) { return std::ranges::find(ids, id) != ids.end(); }

// The looser of what the input allows and what the variant declares it needs.
Tolerance tolerance_for(const VariantSpec& variant, const StressCase& c) {
    Tolerance t = c.tolerance;
    if (const auto& v = variant.stress_tolerance) {
        t.max_abs = std::max(t.max_abs, v->max_abs);
        t.mean_abs = std::max(t.mean_abs, v->mean_abs);
        t.edge_fraction = std::max(t.edge_fraction, v->edge_fraction);
    }
    return t;
}

// The case's parameters the variant declares, or why one is out of its range.
std::optional<std::string> case_params(const VariantSpec& v, const StressCase& c, std::map<std::string, double>& out) {
    for (const auto& [name, value] : c.params) {
        const auto p = v.params.find(name);
        if (p == v.params.end()) continue;
        if (p->second.outside(value))
            return fmt::format("{} = {} is outside the variant's range [{}, {}]", name, value, p->second.min, p->second.max);
        out[name] = value;
    }
    return std::nullopt;
}

Image draw(GlContext& context, const PreparedCase& prepared, ProgramCache& programs) {
    const CaseRenderer renderer(context, prepared, &programs);
    renderer.draw_frame();
    return renderer.read();
}

void write_evidence(const std::filesystem::path& dir, const StressScore& s, const Image& image, const ReferenceImage& reference) {
    const std::string stem = case_file_stem(s.variant + "@" + s.stress_case);
    write_case_images(dir, stem, image);
    // Heatmaps show absolute differences; the score's error is relative above 1.
    write_difference_heatmap(dir, stem, "reference", image, to_image(reference));
}

class CaseRun {
public:
    CaseRun(GlContext& context, const DataPaths& paths, const StressCase& c, ProgramCache& programs)
        : context_(&context), paths_(&paths), case_(&c), programs_(&programs), references_(context, paths) {}

    StressScore score(const VariantSpec& v, const StressOptions& options) {
        RenderCase request{.scene = case_->scene.name, .width = case_->width, .height = case_->height};
        if (const auto why = case_params(v, *case_, request.params)) return named({.reason = *why}, v);
        const GlLimits& limits = context_->info().limits;
        if (case_->max_light_count) request.light_count = std::min(*case_->max_light_count, light_capacity(v, limits));
        const PreparedCase prepared = prepare_case(v, case_->scene, *paths_, limits, request);
        PreparedCase moved = prepared;
        move_first_light_one_ulp(moved.scene);
        const Image image = draw(*context_, prepared, *programs_);
        const ReferenceImage& reference = references_.reference(prepared);
        StressScore s = named(score_stress_image(image, draw(*context_, moved, *programs_), reference, tolerance_for(v, *case_)), v);
        s.light_count = static_cast<int>(prepared.scene.lights.size());
        if (options.images_dir && s.verdict != StressVerdict::robust) write_evidence(*options.images_dir, s, image, reference);
        return s;
    }

private:
    StressScore named(StressScore s, const VariantSpec& v) const {
        s.variant = v.id;
        s.stress_case = case_->name;
        return s;
    }

    GlContext* context_;
    const DataPaths* paths_;
    const StressCase* case_;
    ProgramCache* programs_;
    ReferenceCache references_;  // per case: its references are of no use to the next
};

// The variants a case drives: those that run on its base scene and can shade
// it, plus any it names in `catches` or `holds`.
std::vector<const VariantSpec*> stress_variants(const Catalogue& catalogue, const StressCase& c, const std::regex& pattern,
                                                const std::string& family) {
    std::vector<const VariantSpec*> out;
    for (const VariantSpec& v : catalogue.variants()) {
        const bool named = named_in(c.catches, v.id) || named_in(c.holds, v.id);
        if (!named && !named_in(v.scenes, c.base_scene)) continue;
        if (!std::regex_search(v.id, pattern) || (!family.empty() && v.family != family) || why_not_applicable(v, c.scene)) continue;
        out.push_back(&v);
    }
    return out;
}

}  // namespace

void move_first_light_one_ulp(Scene& scene) {
    if (scene.lights.empty()) return;
    next_ulp(scene.lights.front().position);
    next_ulp(scene.lights.front().world_position);
}

std::vector<std::string> expectation_failures(const StressReport& report, const Catalogue& catalogue) {
    std::vector<std::string> failures;
    const auto verdict_of = [&](const std::string& variant, const std::string& stress_case) -> const StressScore* {
        const auto it = std::ranges::find_if(report.scores, [&](const StressScore& s) {
            return s.variant == variant && s.stress_case == stress_case;
        });
        return it == report.scores.end() ? nullptr : &*it;
    };
    const auto describe = [](const StressScore& s) {
        return fmt::format("{} on {} is {}{}", s.variant, s.stress_case, to_string(s.verdict), s.reason.empty() ? "" : ": " + s.reason);
    };
    for (const StressScore& s : report.scores)
        if (catalogue.variant(s.variant).stress_robust && s.verdict != StressVerdict::robust && s.verdict != StressVerdict::skipped)
            failures.push_back(fmt::format("{} ([stress] robust = true)", describe(s)));
    for (const StressCase& c : report.cases) {
        for (const std::string& id : c.catches)
            if (const StressScore* s = verdict_of(id, c.name);
                s && s->verdict != StressVerdict::fragile && s->verdict != StressVerdict::broken)
                failures.push_back(fmt::format("{} (the case's `catches` expects fragile or broken)", describe(*s)));
        for (const std::string& id : c.holds)
            if (const StressScore* s = verdict_of(id, c.name); s && s->verdict != StressVerdict::robust)
                failures.push_back(fmt::format("{} (the case's `holds` expects robust)", describe(*s)));
    }
    return failures;
}

StressReport run_stress(GlContext& context, const Catalogue& catalogue, const DataPaths& paths,
                        const std::vector<StressCase>& cases, const StressOptions& options, const StressProgress& progress,
                        const StressCheckpoint& checkpoint) {
    const std::vector<StressPlanEntry> plan = stress_plan(catalogue, cases, options);
    StressReport report;
    ProgramCache programs;
    std::size_t done = 0, total = 0;
    for (const StressPlanEntry& entry : plan) total += entry.variants.size();
    for (const StressPlanEntry& entry : plan) {
        CaseRun run(context, paths, *entry.stress_case, programs);
        for (const VariantSpec* v : entry.variants) {
            report.scores.push_back(run.score(*v, options));
            if (progress)
                progress(fmt::format("[{}/{}] {} on {}: {}", ++done, total, v->id, entry.stress_case->name,
                                     to_string(report.scores.back().verdict)));
        }
        report.cases.push_back(*entry.stress_case);
        if (checkpoint) checkpoint(report);
    }
    return report;
}

std::vector<StressPlanEntry> stress_plan(const Catalogue& catalogue, const std::vector<StressCase>& cases,
                                         const StressOptions& options) {
    const std::regex case_pattern = filter_pattern("--cases", options.case_filter);
    const std::regex variant_pattern = filter_pattern("--filter", options.filter);
    std::vector<StressPlanEntry> plan;
    for (const StressCase& c : cases) {
        if (!std::regex_search(c.name, case_pattern)) continue;
        std::vector<const VariantSpec*> variants = stress_variants(catalogue, c, variant_pattern, options.family);
        if (!variants.empty()) plan.push_back({&c, std::move(variants)});
    }
    return plan;
}

}  // namespace litbench
