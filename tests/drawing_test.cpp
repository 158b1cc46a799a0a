// The chart helpers of bench/report/drawing.py, run by the real python3 and
// matplotlib: what a reader sees on an axis.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace lt = litbench::testing;

namespace {

// The visible tick labels of a forest plot over rows of these (ratio, low,
// high), one line per plot, labels separated by '|'.
std::string forest_tick_labels(const std::string& rows) {
    const auto report_dir = std::filesystem::path(LITBENCH_TEST_DATA).parent_path().parent_path() / "bench" / "report";
    const std::string script = "import sys; sys.path.insert(0, '" + report_dir.string() + "')\n"
                               "from drawing import forest, plt\n"
                               "for rows in " + rows + ":\n"
                               "    fig, ax = plt.subplots(figsize=(9, 3))\n"
                               "    forest(ax, [(f'v{i}', r, lo, hi, '') for i, (r, lo, hi) in enumerate(rows)], 0.02)\n"
                               "    fig.canvas.draw()\n"
                               "    low, high = ax.get_xlim()\n"
                               "    ticks = ax.xaxis.get_major_ticks() + ax.xaxis.get_minor_ticks()\n"
                               "    print('|'.join(t.label1.get_text() for t in ticks if t.label1.get_text() and low <= t.get_loc() <= high))\n";
    const auto file = lt::temporary_folder("drawing") / "ticks.py";
    std::ofstream(file) << script;
    return lt::run_shell("/usr/bin/python3 -B " + file.string()).output;
}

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
