#include <cmath>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "compare/catalogue_check.hpp"
#include "core/error.hpp"

namespace litbench::cli {
namespace {

std::string sci(double v) { return std::isfinite(v) ? fmt::format("{:.2e}", v) : "inf"; }
std::string db(double v) { return std::isfinite(v) ? fmt::format("{:.1f}", v) : "inf"; }

void print_report(const CheckReport& report) {
    Table variants({"variant", "scene", "gates", "ref max", "ref p99", "ref mean", "PSNR dB"});
    for (const auto& v : report.variants)
        variants.add({v.variant, v.scene, v.gates.pass ? "ok" : "FAIL: " + v.gates.reason, sci(v.error.max_abs),
                      sci(v.error.p99_abs), sci(v.error.mean_abs), db(v.error.psnr_db)});
    fmt::print("Images against the float64 reference\n");
    variants.print();

    Table pairs({"variant", "relation", "other", "scene", "max abs", "at", "mean", "PSNR dB", "edge px", "verdict"});
    for (const auto& p : report.pairs) {
        const auto& d = p.verdict.diff;
        const std::string verdict = !p.gated() ? "reported" : p.verdict.pass ? "PASS" : "FAIL: " + p.verdict.reason;
        pairs.add({p.a, to_string(p.kind), p.b, p.scene, sci(d.max_abs), fmt::format("{},{}", d.max_x, d.max_y), sci(d.mean_abs),
                   db(d.psnr_db), std::to_string(p.verdict.edge_pixels), verdict});
    }
    fmt::print("\nDeclared relations\n");
    pairs.print();
}

}  // namespace

Command add_check(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("check", "gate every variant's image, score it against the float64 reference, check relations");
    struct Options {
        std::string filter, family, size = "800x600";
        ImagesOption images;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("--filter", o->filter, "regex on variant ids");
    sub->add_option("--family", o->family, "only this family's variants (see `litbench list`)");
    sub->add_option("--size", o->size, "WIDTHxHEIGHT")->capture_default_str();
    add_images_option(sub, o->images, "each variant's PNG and EXR and each pair's heatmap", "results/check");
    return {sub, [&common, o] {
                const DataPaths paths = data_paths(common.data_root);
                const Catalogue catalogue = load_catalogue(common);
                check_family(catalogue, o->family);
                CheckOptions options{.filter = o->filter, .family = o->family};
                std::tie(options.width, options.height) = size_argument(o->size);
                // Checked before the GL context: like run and stress, a selection of nothing is a usage error.
                if (checked_variants(catalogue, options).empty()) throw InputError("no variant matches --filter and --family");
                options.images_dir = o->images.folder("results/check");
                GlContext context(context_options(common));
                const CheckReport report = check_catalogue(context, catalogue, paths, options, progress_printer());
                end_progress();
                print_report(report);
                const bool pass = report.pass();
                fmt::print("\ncheck {}: {} images, {} pairs\n", pass ? "passed" : "FAILED", report.variants.size(), report.pairs.size());
                return pass ? 0 : 1;
            }};
}

}  // namespace litbench::cli
