#!/usr/bin/python3 -B
"""Charts and an HTML report of one litbench run, or a chart of two runs compared.

    charts.py DIR [--cache CACHE]                   DIR/charts/*.png|svg and DIR/report.html
    charts.py --compare VERDICTS --out STEM         STEM.png and STEM.svg from `litbench compare --json`

Everything comes from results.json (Google Benchmark's schema with litbench's
fields on each "<id>_median" aggregate) and, for the report's image grid,
DIR/images/. The results describe what was measured; this script only
interprets them, so it names no variant, scene or family. Every chart reads
through results_reader.py; drawing.py holds what the chart modules share, and
each *_charts.py one family of charts; report_page.py writes report.html.

With --cache, a chart whose inputs (the cases and context it draws, and this
script) are unchanged since it was last drawn into CACHE/charts/ is copied from
there instead of drawn again, and matplotlib is imported only when something
must be drawn: a cached rerun costs little more than reading results.json.

Exit codes as litbench's: 0 done, 2 the results are unreadable or malformed
(the message names the file and the key).

Run it with Debian's /usr/bin/python3: that is the interpreter whose
python3-matplotlib package (with numpy) scripts/common.sh installs.
"""

import argparse
import math
import sys
from pathlib import Path

import drawing
from drawing import ChartStore, forest, load_matplotlib, plt, save_figure, sizes_text, write_text
from cost_charts import instruction_charts
from error_charts import error_chart
from frame_time_charts import frame_time_charts
from history_charts import history_charts
from precision_charts import precision_charts
from ratio_charts import forest_charts
from report_page import report_html
from results_reader import ResultsError, read_json, read_run, read_stress, required
from stress_charts import stress_chart
from sweep_charts import SWEEPS, sweep_charts


EXIT_INPUT_ERROR = 2


def report(folder, cache=None):
    drawing.STORE = ChartStore(cache)
    folder = Path(folder)
    if not folder.is_dir():
        raise ResultsError(f"{folder}: {'not a folder' if folder.exists() else 'no such folder'} (give the results folder holding results.json)")
    run = read_run(folder)
    charts_folder = folder / "charts"
    charts = forest_charts(run, charts_folder)
    charts += error_chart(run, charts_folder)
    charts += precision_charts(run, charts_folder)
    charts += frame_time_charts(run, charts_folder)
    charts += instruction_charts(run, charts_folder)
    charts += history_charts(run, charts_folder)
    for sweep in SWEEPS:
        charts += sweep_charts(run, charts_folder, sweep)
    stress = read_stress(folder)
    if stress is not None:
        charts += stress_chart(stress, charts_folder)
    write_text(folder / "report.html", report_html(folder, run, charts, stress))
    store = drawing.STORE
    reused = f" ({store.reused} unchanged, copied from {store.folder})" if store.folder else ""
    print(f"wrote {len(charts)} charts (PNG and SVG) into {charts_folder}{reused}, and {folder / 'report.html'}")


def compared_ratios(verdicts):
    """[(id, ratio, low, high, basis)] from `litbench compare --json`, in its order."""
    where = verdicts.get("source", "compare JSON")
    rows = []
    for i, b in enumerate(verdicts.get("benchmarks", [])):
        for key, kind in (("id", "string"), ("ratio", "number"), ("ci_low", "number"), ("ci_high", "number"), ("basis", "string")):
            required(b, key, kind, f"{where}: benchmarks[{i}]")
        high = math.inf if b["ci_high"] is None else b["ci_high"]  # JSON's null: no interval
        rows.append((b["id"], b["ratio"], b["ci_low"], high, b["basis"]))
    return rows


def compare(verdicts_path, out_stem):
    """The verdicts `litbench compare` computed, drawn: this script recomputes nothing."""
    load_matplotlib()
    verdicts = read_json(Path(verdicts_path))
    verdicts["source"] = verdicts_path
    before, after = read_run(verdicts["before"]), read_run(verdicts["after"])
    rows = compared_ratios(verdicts)
    if not rows:
        raise ResultsError(f"{before.source} and {after.source}: the two runs share no benchmark (key 'run_name')")
    fig, ax = plt.subplots(figsize=(9, 1.6 + 0.32 * len(rows)))
    forest(ax, [(i, r, lo, hi, f" on {basis}") for i, r, lo, hi, basis in rows])
    ax.set_xlabel("after / before on the basis `litbench compare` judged (ratio to the baseline, to the anchor, or time), 95% CI")
    device = after.device if after.device == before.device else f"{before.device} → {after.device}"
    ax.set_title(f"{after.source.parent.name} against {before.source.parent.name}: red slower, green faster\n"
                 f"{device} · {after.driver} · {sizes_text(after, after.cases)}", fontsize=9, loc="left")
    fig.tight_layout()
    png = save_figure(fig, out_stem)
    print(f"wrote {png} and {png.with_suffix('.svg')}")


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description="charts and an HTML report of litbench results")
    parser.add_argument("folder", nargs="?", help="results folder: writes FOLDER/charts/ and FOLDER/report.html")
    parser.add_argument("--compare", metavar="VERDICTS", help="chart the verdicts of `litbench compare --json`")
    parser.add_argument("--out", help="file stem of the --compare chart (writes STEM.png and STEM.svg)")
    parser.add_argument("--cache", help="folder of charts drawn before: unchanged ones are copied from CACHE/charts/, new ones stored there")
    args = parser.parse_args(argv)
    if bool(args.compare) == bool(args.folder):
        parser.error("give either a results folder or --compare VERDICTS --out STEM")
    if args.compare and not args.out:
        parser.error("--compare needs --out STEM")
    return args


def main(argv):
    args = parse_arguments(argv)  # argparse exits 2 on a usage error, as litbench does
    try:
        if args.compare:
            compare(args.compare, args.out)
        else:
            report(args.folder, args.cache)
    except ResultsError as error:
        print(f"charts.py: {error}", file=sys.stderr)
        return EXIT_INPUT_ERROR
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
