#include "synthetic_run.hpp"

#include <random>

#include <fmt/core.h>

namespace litbench::testing {

RunResults synthetic_run(const SyntheticRun& s) {
    std::mt19937 random(s.seed);
    std::lognormal_distribution<double> noise(0.0, 0.01);
    RunResults r;
    r.context.date = fmt::format("2026-01-01T00:{:02}:{:02}", s.index / 60, s.index % 60);
    r.context.gl_renderer = "llvmpipe (test)", r.context.driver = "4.5 test", r.context.gl_version = "4.5 test";
    r.context.cpu_model = "test CPU", r.context.num_cpus = 2, r.context.size = "64x48";
    r.context.git_commit = fmt::format("c{}", s.index);
    r.context.settings = RunSettingsRecord{.max_noise = 0.02, .visits = 2};
    r.context.anchor = AnchorRecord{.hash = s.anchor_hash, .median_ns = s.anchor_ns, .ci_low_ns = s.anchor_ns * 0.999, .ci_high_ns = s.anchor_ns * 1.001};
    for (const auto& [id, ratio, hash] : {std::tuple{"f/base@s", 1.0, s.base_hash}, std::tuple{"f/member@s", s.member_ratio, s.member_hash}}) {
        CaseResult c;
        c.id = id, c.family = "f", c.group = "f@s", c.baseline = "f/base@s", c.source_hash = hash, c.visits = 2;
        c.variant = c.id.substr(0, c.id.find('@'));
        const double anchor_ratio = s.base_anchor * ratio;
        for (int i = 0; i < 20; ++i) {
            c.samples_ns.push_back(s.anchor_ns * anchor_ratio * noise(random));
            c.sample_visits.push_back(i / 10);
            if (c.id != c.baseline) c.ratio_blocks.push_back(ratio * noise(random));
            c.anchor_blocks.push_back(anchor_ratio * noise(random));
            c.block_visits.push_back(i / 10);
        }
        c.median_ns = s.anchor_ns * anchor_ratio;
        c.ratio = ratio, c.ratio_low = ratio * 0.99, c.ratio_high = ratio * 1.01;
        c.anchor = AnchorRatio{.ratio = anchor_ratio, .low = anchor_ratio * 0.99, .high = anchor_ratio * 1.01};
        r.cases.push_back(c);
    }
    return r;
}

}  // namespace litbench::testing
