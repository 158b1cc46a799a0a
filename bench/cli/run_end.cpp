#include "cli/run_end.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "results/summary_markdown.hpp"

namespace litbench::cli {
namespace {

void print_accounting(const RunAccounting& a) {
    const auto pct = [&](double s) { return a.total_s > 0 ? 100 * s / a.total_s : 0; };
    fmt::print("\nwall time {:.1f} s: measured frames {:.1f} s ({:.1f}%), warm-up {:.1f} s ({:.1f}%), compile {:.2f} s ({:.1f}%), "
               "timer check {:.2f} s ({:.1f}%), reference {:.1f} s ({:.1f}%), images {:.1f} s ({:.1f}%), counting {:.2f} s ({:.1f}%), "
               "static mix {:.2f} s ({:.1f}%), other {:.2f} s ({:.1f}%)\n",
               a.total_s, a.measured_s, pct(a.measured_s), a.warmup_s, pct(a.warmup_s), a.compile_s, pct(a.compile_s), a.timer_check_s,
               pct(a.timer_check_s), a.reference_s, pct(a.reference_s), a.images_s, pct(a.images_s), a.counting.pipeline_s,
               pct(a.counting.pipeline_s), a.counting.static_mix_s, pct(a.counting.static_mix_s), a.other_s(), pct(a.other_s()));
    if (a.counting.clock_s > 0) fmt::print("shader clock's instrumented frames {:.2f} s ({:.1f}%)\n", a.counting.clock_s, pct(a.counting.clock_s));
}

}  // namespace

void print_run_end(const RunResults& results, EndDetail detail, const RunAccounting& accounting, const std::filesystem::path& out) {
    if (detail == EndDetail::findings_only) {
        for (const Finding& f : results.findings) fmt::print("{}\n", finding_line(f));
        return;
    }
    if (detail == EndDetail::verbose) {
        fmt::print("{}", group_tables_markdown(results));
        print_accounting(accounting);
        fmt::print("\n");
    }
    fmt::print("{}", run_end_text(results));
    fmt::print("results: {}\n", (out / "results.json").string());
}

}  // namespace litbench::cli
