#include "compare/catalogue_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include <fmt/core.h>

#include "compare/evidence.hpp"
#include "core/file_stem.hpp"
#include "core/filter_pattern.hpp"
#include "draw/render_case.hpp"
#include "reference/reference_cache.hpp"

namespace litbench {

bool CheckReport::pass() const {
    for (const auto& v : variants)
        if (!v.gates.pass) return false;
    for (const auto& p : pairs)
        if (p.gated() && !p.verdict.pass) return false;
    return true;
}

std::vector<const VariantSpec*> checked_variants(const Catalogue& catalogue, const CheckOptions& options) {
    const std::regex filter = filter_pattern("--filter", options.filter);
    std::vector<const VariantSpec*> out;
    for (const VariantSpec& v : catalogue.variants())
        if (std::regex_search(v.id, filter) && (options.family.empty() || v.family == options.family)) out.push_back(&v);
    return out;
}

CheckReport check_catalogue(GlContext& context, const Catalogue& catalogue, const DataPaths& paths,
                            const CheckOptions& options, const Progress& progress) {
    CheckReport report;
    ReferenceCache references(context, paths);
    std::map<std::pair<std::string, std::string>, Image> images;  // (variant, scene)

    for (const VariantSpec* checked : checked_variants(catalogue, options)) {
        const VariantSpec& v = *checked;
        for (const std::string& scene : v.scenes) {
            const PreparedCase prepared = prepare_case(catalogue, paths, context.info().limits,
                                                       {.scene = scene, .variant = v.id, .width = options.width, .height = options.height});
            const CaseRenderer renderer(context, prepared);
            renderer.draw_frame();
            Image image = renderer.read();
            VariantCheck check{v.id, scene, gate_image(image, v.may_be_blank), reference_error(image, references.reference(prepared))};
            if (options.images_dir) write_case_images(*options.images_dir, case_file_stem(v.id + "@" + scene), image);
            if (progress) progress(fmt::format("rendered {} on {}", v.id, scene));
            report.variants.push_back(std::move(check));
            images.emplace(std::pair{v.id, scene}, std::move(image));
        }
    }
    for (const VariantSpec& v : catalogue.variants())
        for (const Relation& r : v.relations)
            for (const std::string& scene : v.scenes) {
                const auto a = images.find({v.id, scene});
                const auto b = images.find({r.other, scene});
                if (a == images.end() || b == images.end()) continue;  // filtered out, or no shared scene
                PairCheck pair{v.id, r.other, scene, r.kind, {}};
                pair.verdict = r.kind == RelationKind::must_differ ? check_must_differ(a->second, b->second)
                                                                   : check_identical(a->second, b->second, r.tolerance);
                if (options.images_dir)
                    write_difference_heatmap(*options.images_dir, case_file_stem(v.id + "@" + scene),
                                             case_file_stem(r.other + "@" + scene), a->second, b->second);
                report.pairs.push_back(std::move(pair));
            }
    return report;
}

}  // namespace litbench
