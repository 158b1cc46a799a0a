// The chart helpers of bench/report/drawing.py, run by the real python3 and
// matplotlib: what a reader sees on an axis.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace lt = litbench::testing;

namespace {

// What `script` prints, run with bench/report on its path.
std::string run_report_python(const std::string& name, const std::string& script) {
    const auto report_dir = std::filesystem::path(LITBENCH_TEST_DATA).parent_path().parent_path() / "bench" / "report";
    const auto file = lt::temporary_folder("drawing") / (name + ".py");
    std::ofstream(file) << "import sys; sys.path.insert(0, '" + report_dir.string() + "')\n" + script;
    return lt::run_shell("/usr/bin/python3 -B " + file.string()).output;
}

// The visible tick labels of a forest plot over rows of these (ratio, low,
// high), one line per plot, labels separated by '|'.
std::string forest_tick_labels(const std::string& rows) {
    return run_report_python("ticks", "from drawing import forest, plt\n"
                                      "for rows in " + rows + ":\n"
                                      "    fig, ax = plt.subplots(figsize=(9, 3))\n"
                                      "    forest(ax, [(f'v{i}', r, lo, hi, '') for i, (r, lo, hi) in enumerate(rows)], 0.02)\n"
                                      "    fig.canvas.draw()\n"
                                      "    low, high = ax.get_xlim()\n"
                                      "    ticks = ax.xaxis.get_major_ticks() + ax.xaxis.get_minor_ticks()\n"
                                      "    print('|'.join(t.label1.get_text() for t in ticks if t.label1.get_text() and low <= t.get_loc() <= high))\n");
}

// A light sweep as results.json holds it, read by results_reader and drawn by
// sweep_charts.draw_model: two lines with their bands, one crossover at 50
// lights whose lines' intervals overlap from 40 to 62; and an older file's
// sweep, whose crossover has no span. Printed: what the axes hold.
const char* light_sweep_script = R"(import json
import matplotlib.collections
from drawing import plt
from results_reader import read_light_sweeps
from sweep_charts import draw_model
def line(variant, fixed, per_light, band=True):
    points = [{"lights": l, "ns": fixed + per_light * l, "low": 0.9 * (fixed + per_light * l), "high": 1.1 * (fixed + per_light * l)}
              for l in (1, 10, 100)]
    return dict({"variant": variant, "fixed_ns": fixed, "per_light_ns": per_light, "per_light_low": per_light, "per_light_high": per_light},
                **({"band": points} if band else {}))
def sweep(band, crossover):
    return {"family": "f", "scene": "s", "axes": {}, "fewest_lights": 1, "most_lights": 100,
            "lines": [line("f/a", 1e6, 2e4, band), line("f/b", 1.5e6, 1e4, band)], "crossovers": [crossover]}
data = {"light_sweeps": [sweep(True, {"a": "f/a", "b": "f/b", "lights": 50, "time_ns": 2e6, "lights_low": 40, "lights_high": 62}),
                         sweep(False, {"a": "f/a", "b": "f/b", "lights": 50, "time_ns": 2e6})]}
new, old = read_light_sweeps(data, "results.json")
fig, ax = plt.subplots()
draw_model(ax, new, {"f/a": "C0", "f/b": "C1"})
print(json.dumps({"older_crossovers": len(old["crossovers"]),
                  "markers": [l.get_xdata().tolist() for l in ax.lines if l.get_marker() == "X"],
                  "bars": [s[:, 0].tolist() for c in ax.containers for bars in c.lines[2] for s in bars.get_segments()],
                  "bands": sum(isinstance(c, matplotlib.collections.PolyCollection) for c in ax.collections)}))
)";

}  // namespace

TEST(Drawing, EveryRatioTickIsLabelledDistinctlyOnNarrowAndWideAxes) {
    const std::string narrow = "[(0.998, 0.996, 1.0), (1.012, 1.004, 1.018)]";  // 0.995 to 1.02: ticks 0.005 apart
    const std::string tiny = "[(1.0001, 1.00005, 1.0002), (0.9999, 0.99985, 0.99995)]";
    const std::string wide = "[(0.35, 0.3, 0.4), (2.5, 2.2, 2.9)]";
    const std::string output = forest_tick_labels("[" + narrow + ", " + tiny + ", " + wide + "]");
    std::istringstream lines(output);
    std::string line;
    int plots = 0;
    while (std::getline(lines, line)) {
        std::set<std::string> seen;
        std::istringstream labels(line);
        int count = 0;
        for (std::string label; std::getline(labels, label, '|'); ++count)
            EXPECT_TRUE(seen.insert(label).second) << "tick label '" << label << "' appears twice on plot " << plots << ": " << line;
        EXPECT_GE(count, 3) << "plot " << plots << " has too few labelled ticks to read: " << line;
        ++plots;
    }
    EXPECT_EQ(plots, 3) << output;
}

TEST(Drawing, TheLightChartDrawsEachLinesBandAndOnlyTheCrossoversResultsGive) {
    const std::string output = run_report_python("sweep", light_sweep_script);
    const std::size_t printed = output.find('{');
    ASSERT_NE(printed, std::string::npos) << output;
    const nlohmann::json drawn = nlohmann::json::parse(output.substr(printed), nullptr, false);
    ASSERT_FALSE(drawn.is_discarded()) << output;
    EXPECT_EQ(drawn["bands"], 2) << "a band per line: " << output;
    ASSERT_EQ(drawn["markers"].size(), 1u) << "the one crossover results.json gives: " << output;
    EXPECT_EQ(drawn["markers"][0], nlohmann::json::array({50.0}));
    ASSERT_EQ(drawn["bars"].size(), 1u) << output;
    EXPECT_EQ(drawn["bars"][0], nlohmann::json::array({40.0, 62.0})) << "its bar: where the lines' intervals overlap";
    EXPECT_EQ(drawn["older_crossovers"], 0) << "an older file's crossover was never checked against the lines' intervals";
}
