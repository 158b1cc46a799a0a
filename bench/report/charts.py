#!/usr/bin/python3
"""Charts and an HTML report of one litbench run, or a chart of two runs compared.

    charts.py DIR [--cache CACHE]                   DIR/charts/*.png|svg and DIR/report.html
    charts.py --compare VERDICTS --out STEM         STEM.png and STEM.svg from `litbench compare --json`

Everything comes from results.json (Google Benchmark's schema with litbench's
fields on each "<id>_median" aggregate) and, for the report's image grid,
DIR/images/. The results describe what was measured; this script only
interprets them, so it names no variant, scene or family.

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
import dataclasses
import functools
import glob
import hashlib
import html
import json
import math
import os
import re
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import quote

# matplotlib and numpy: imported by load_matplotlib() when a chart must be drawn.
matplotlib = plt = ticker = np = PlainLogFormatter = None


def load_matplotlib():
    """Imports matplotlib (about a second) once, on the first chart that is drawn rather than copied."""
    global matplotlib, plt, ticker, np, PlainLogFormatter
    if matplotlib is not None:
        return
    import matplotlib as mpl
    mpl.use("Agg")  # no display: charts are files
    import matplotlib.patches  # noqa: F401  (stress_chart's rectangles)
    import matplotlib.pyplot as pyplot
    import numpy
    from matplotlib import ticker as mpl_ticker

    # The same input twice gives the same SVG bytes: no timestamp, fixed element ids.
    mpl.rcParams["svg.hashsalt"] = "litbench"

    class PlainLog(mpl_ticker.LogFormatter):
        """Log ticks labelled 0.1, 2, 50 rather than 1e-01 or 5x10^1: times and percentages read as numbers.
        LogFormatter still decides which minor ticks get a label (all on short axes, none on long ones)."""

        def _num_to_string(self, x, vmin, vmax):
            return f"{x:.4g}"

    matplotlib, plt, ticker, np, PlainLogFormatter = mpl, pyplot, mpl_ticker, numpy, PlainLog


SAVE_METADATA = {"png": {"Software": None}, "svg": {"Date": None}}

EXIT_INPUT_ERROR = 2
ERROR_FLOOR = 1e-9  # a zero error has no place on a log axis; it is drawn here and labelled so


class ResultsError(Exception):
    """Malformed or unreadable input: one message naming the file and the key."""


# ---------------------------------------------------------------- reading


@dataclass
class Case:
    id: str
    variant: str
    family: str
    scene: str
    group: str
    baseline: str
    axes: dict
    width: int
    height: int
    median_ns: float
    ci_low_ns: float
    ci_high_ns: float
    noise: float
    noisy: bool
    stop_reason: str
    sample_count: int
    noise_history: list
    ratio: float
    ratio_low: float
    ratio_high: float
    ref_max_abs: float
    ref_p99_abs: float
    pareto: bool
    samples_ns: list = field(default_factory=list)  # the "iteration" entries, in order
    anchor_ratio: float = 0.0  # time relative to the anchor workload (0: results older than the anchor)
    visits: int = 1
    why: str = ""  # what differs from the baseline in counted fragments and instruction mix (litbench writes it)

    @property
    def is_baseline(self):
        return self.id == self.baseline

    @property
    def axes_text(self):
        return ", ".join(f"{k}={v}" for k, v in sorted(self.axes.items())) or "-"


@dataclass
class Run:
    source: Path
    context: dict
    cases: list
    findings: list = field(default_factory=list)  # litbench's recommendation per family (empty in older results)

    @property
    def device(self):
        return self.context["gl_renderer"]

    @property
    def driver(self):
        return self.context["gl_version"]

    @property
    def settings(self):
        settings = self.context.get("settings")
        return settings if isinstance(settings, dict) else {}


# key -> (Case attribute, kind). Kinds say what JSON may hold: "number" also
# takes null, which litbench writes for infinity (a perfect PSNR, say).
CASE_KEYS = {
    "run_name": ("id", "string"),
    "variant": ("variant", "string"),
    "family": ("family", "string"),
    "scene": ("scene", "string"),
    "group": ("group", "string"),
    "baseline": ("baseline", "string"),
    "axes": ("axes", "object"),
    "width": ("width", "integer"),
    "height": ("height", "integer"),
    "real_time": ("median_ns", "number"),
    "ci_low": ("ci_low_ns", "number"),
    "ci_high": ("ci_high_ns", "number"),
    "noise": ("noise", "number"),
    "noisy": ("noisy", "boolean"),
    "stop_reason": ("stop_reason", "string"),
    "samples": ("sample_count", "integer"),
    "noise_history": ("noise_history", "array"),
    "ratio": ("ratio", "number"),
    "ratio_low": ("ratio_low", "number"),
    "ratio_high": ("ratio_high", "number"),
    "ref_max_abs": ("ref_max_abs", "number"),
    "ref_p99_abs": ("ref_p99_abs", "number"),
    "pareto": ("pareto", "boolean"),
}
# Written since litbench measured in visits with an anchor; older results lack them.
PAIRED_KEYS = {"anchor_ratio": ("anchor_ratio", "number"), "visits": ("visits", "integer")}
CONTEXT_KEYS = ("gl_renderer", "gl_version", "size")  # every chart title needs them
# What results.json's "findings" rows hold (recommend() in bench/results writes them).
FINDING_KEYS = {"family": "string", "where": "string", "groups": "array", "against": "string", "recommended": "string",
                "why": "string", "ratio": "number", "ratio_low": "number", "ratio_high": "number", "ratio_min": "number",
                "ratio_max": "number", "verdict": "string", "floor": "number", "scored": "boolean", "ref_p99_abs": "number",
                "ref_max_abs": "number", "stress": "string", "stress_case": "string", "passed_over": "string"}


def is_kind(value, kind):
    # bool is an int in Python, so it is ruled out of the numeric kinds explicitly.
    if kind == "number":
        return value is None or (isinstance(value, (int, float)) and not isinstance(value, bool))
    if kind == "integer":
        return isinstance(value, int) and not isinstance(value, bool)
    return isinstance(value, {"string": str, "object": dict, "array": list, "boolean": bool}[kind])


def required(entry, key, kind, where):
    if key not in entry:
        raise ResultsError(f"{where}: missing key '{key}'")
    value = entry[key]
    if not is_kind(value, kind):
        raise ResultsError(f"{where}: key '{key}' should be a {kind}, not {json.dumps(value)[:40]}")
    return math.inf if value is None else value


def results_file(path):
    """A results folder or its results.json, as `litbench compare` takes them."""
    path = Path(path)
    return path / "results.json" if path.is_dir() else path


def read_json(file):
    try:
        with open(file, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise ResultsError(f"{file}: cannot read results ({e.strerror})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ResultsError(f"{file}: not JSON ({e})") from None


def case_from(entry, where):
    values = {attr: required(entry, key, kind, where) for key, (attr, kind) in CASE_KEYS.items()}
    # litbench writes infinity as null: an interval too few samples could give, or a perfect PSNR.
    values.update({attr: math.inf for key, (attr, kind) in CASE_KEYS.items() if kind == "number" and values[attr] is None})
    if "visits" in entry:
        values.update({attr: required(entry, key, kind, where) for key, (attr, kind) in PAIRED_KEYS.items()})
    if "why" in entry:
        values["why"] = required(entry, "why", "string", where)
    for name, value in values["axes"].items():
        if not isinstance(value, str):
            raise ResultsError(f"{where}: key 'axes.{name}' should be a string")
    for i, point in enumerate(values["noise_history"]):
        if not (isinstance(point, list) and len(point) == 2 and all(is_kind(v, "number") for v in point)):
            raise ResultsError(f"{where}: key 'noise_history[{i}]' should be [measuring_s, noise]")
    return Case(**values)


def read_run(path):
    file = results_file(path)
    data = read_json(file)
    if not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
        raise ResultsError(f"{file}: missing key 'benchmarks' (not a litbench results file: no benchmarks[] array)")
    cases, samples = [], {}
    for i, entry in enumerate(data["benchmarks"]):
        where = f"{file}: benchmarks[{i}]"
        if not isinstance(entry, dict):
            raise ResultsError(f"{where}: should be an object")
        run_type = required(entry, "run_type", "string", where)
        if run_type == "iteration":
            name = required(entry, "run_name", "string", where)
            samples.setdefault(name, []).append(required(entry, "real_time", "number", where))
        elif run_type == "aggregate" and entry.get("aggregate_name") == "median":
            cases.append(case_from(entry, where))
    if not cases:
        raise ResultsError(f"{file}: benchmarks[] holds no median aggregate (key 'aggregate_name' = \"median\")")
    # The context after the cases: a broken case entry is the likelier and more telling fault.
    context = required(data, "context", "object", str(file))
    for key in CONTEXT_KEYS:
        required(context, key, "string", f"{file}: context")
    for c in cases:
        c.samples_ns = samples.get(c.id, [])
    findings = data.get("findings", [])
    if not isinstance(findings, list):
        raise ResultsError(f"{file}: key 'findings' should be an array")
    findings = [{key: required(f if isinstance(f, dict) else {}, key, kind, f"{file}: findings[{i}]") for key, kind in FINDING_KEYS.items()}
                for i, f in enumerate(findings)]
    return Run(file, context, cases, findings)


# ---------------------------------------------------------------- writing


def replace_atomically(target, write):
    """write(temporary) into a hidden sibling, then rename: no reader sees half a file."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(temporary)
        os.replace(temporary, target)
    except BaseException:
        os.unlink(temporary)
        raise


def save_figure(fig, stem):
    """stem.png and stem.svg; returns the PNG's path."""
    for fmt in ("png", "svg"):
        replace_atomically(f"{stem}.{fmt}", lambda t, fmt=fmt: fig.savefig(t, format=fmt, dpi=110, metadata=SAVE_METADATA[fmt]))
    plt.close(fig)
    return Path(f"{stem}.png")


def file_stem(text):
    """A file name from an id or group, as litbench names its images: '/' becomes '_'."""
    return text.replace("/", "_")


def sizes_text(run, cases):
    sizes = sorted({(c.width, c.height) for c in cases}, key=lambda s: s[0] * s[1])
    if len(sizes) == 1:
        return f"{sizes[0][0]}x{sizes[0][1]}"
    return f"{sizes[0][0]}x{sizes[0][1]} to {sizes[-1][0]}x{sizes[-1][1]}" if sizes else run.context["size"]


def set_title(ax, run, what, cases):
    # Every chart says where it was measured: numbers from two machines look alike.
    ax.set_title(f"{what}\n{run.device} · {run.driver} · {sizes_text(run, cases)}", fontsize=9, loc="left")


def ms(ns):
    return ns * 1e-6


def duration_text(ns):
    """A duration in the unit that gives it 1 to 999 of them, three significant figures: 3.92 ms, not 3.92e+03 µs."""
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if abs(ns) >= scale:
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def ci_whiskers(cases):
    """Lengths below and above each median in ms, as errorbar wants them; never negative,
    which matplotlib refuses, should a CI not contain its median."""
    # A case with too few samples for an interval has [0, inf]: no whisker is drawn for it.
    def whisker(ns):
        return max(0.0, ms(ns)) if math.isfinite(ns) else 0.0
    return [[whisker(c.median_ns - c.ci_low_ns) for c in cases], [whisker(c.ci_high_ns - c.median_ns) for c in cases]]


def log_axes(ax, x=True, y=True):
    for on, axis, set_scale in ((x, ax.xaxis, ax.set_xscale), (y, ax.yaxis, ax.set_yscale)):
        if on:
            set_scale("log")
            axis.set_major_formatter(PlainLogFormatter())
            axis.set_minor_formatter(PlainLogFormatter(labelOnlyBase=False, minor_thresholds=(2, 0.5)))


@dataclass
class Chart:
    kind: str  # the report's section
    png: Path
    caption: str


# ---------------------------------------------------------------- drawing only what changed

# What the chart functions read of run.context (titles, the noise target line).
CHARTED_CONTEXT = ("gl_renderer", "gl_version", "size", "settings")


class ChartStore:
    """Charts drawn before, kept under CACHE/charts/<digest>/ with their kinds and captions.
    The digest covers this script's source, the chart function's name and every
    input it draws from, so an edit of either draws the chart afresh."""

    def __init__(self, cache):
        self.folder = Path(cache) / "charts" if cache else None
        self.script = hashlib.sha256(Path(__file__).read_bytes()).hexdigest()
        self.drawn = self.reused = 0

    def digest(self, name, inputs, all_cases):
        def encoded(value):
            if isinstance(value, Run):  # the run's cases only for charts that draw them all
                return {"context": {k: value.context.get(k) for k in CHARTED_CONTEXT}, "cases": value.cases if all_cases else None}
            if dataclasses.is_dataclass(value):
                return {f.name: getattr(value, f.name) for f in dataclasses.fields(value) if not callable(getattr(value, f.name))}
            raise TypeError(f"chart input {type(value).__name__} has no digest")

        text = json.dumps([self.script, name, inputs], default=encoded, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:32]

    def load(self, key, folder):
        """What the chart function returned (a Chart or a list), its files copied into folder; None if never stored."""
        entry = self.folder / key
        try:
            stored = json.loads((entry / "charts.json").read_text(encoding="utf-8"))
            charts = []
            for c in stored["charts"]:
                for fmt in ("png", "svg"):
                    source = entry / f"{c['stem']}.{fmt}"
                    replace_atomically(folder / source.name, lambda t, s=source: shutil.copyfile(s, t))
                charts.append(Chart(c["kind"], folder / f"{c['stem']}.png", c["caption"]))
            self.reused += len(charts)
            return charts if stored["list"] else charts[0]
        except (OSError, ValueError, KeyError, TypeError):
            return None  # never stored, or half: draw it

    def save(self, key, drawn):
        entry = self.folder / key
        charts = drawn if isinstance(drawn, list) else [drawn]
        for c in charts:
            for fmt in ("png", "svg"):
                replace_atomically(entry / c.png.with_suffix(f".{fmt}").name, lambda t, c=c, fmt=fmt: shutil.copyfile(c.png.with_suffix(f".{fmt}"), t))
        stored = {"list": isinstance(drawn, list), "charts": [{"kind": c.kind, "stem": c.png.stem, "caption": c.caption} for c in charts]}
        write_text(entry / "charts.json", json.dumps(stored))  # last: an entry without it is not one


STORE = ChartStore(None)


def drawn_once(all_cases=False):
    """For a chart function f(inputs..., folder) returning a Chart or a list of them:
    with a cache, charts whose inputs are unchanged are copied, not drawn. A
    Run among the inputs counts by its CHARTED_CONTEXT, and by its cases only
    when all_cases says the chart draws every case of the run; a chart that
    reads more of the run must say so here."""

    def decorate(draw):
        @functools.wraps(draw)
        def chart(*args):
            *inputs, folder = args
            key = STORE.digest(draw.__name__, inputs, all_cases) if STORE.folder else None
            stored = STORE.load(key, folder) if key else None
            if stored is not None:
                return stored
            load_matplotlib()
            drawn = draw(*args)
            STORE.drawn += len(drawn) if isinstance(drawn, list) else 1
            if key and drawn != []:  # a chart skipped ([]) says why each time, so it is not stored
                STORE.save(key, drawn)
            return drawn

        return chart

    return decorate


# ---------------------------------------------------------------- per family: forest plots of ratios


def forest(ax, rows, floor=None):
    """Ratios as points with their 95% CIs on a log axis around 1 (the forest plot `compare --chart` draws):
    rows are (label, ratio, low, high, note). Red: the CI is above 1; green: below; grey: it holds 1."""
    y = np.arange(len(rows))
    if floor:
        ax.axvspan(1 - floor, 1 + floor, color="#eeeeee", zorder=0, label=f"within the ±{100 * floor:g}% floor")
    for yi, (_, r, lo, hi, note) in zip(y, rows):
        colour = "#c0392b" if lo > 1 else "#27ae60" if hi < 1 else "#7f8c8d"
        whiskers = [[max(0.0, r - lo)], [max(0.0, hi - r) if math.isfinite(hi) else 0.0]]
        ax.errorbar([r], [yi], xerr=whiskers, fmt="o", color=colour, capsize=3, markersize=4)
        ax.annotate(f"×{r:.3g} [{lo:.3g}, {hi:.3g}]{note}", (r, yi), textcoords="offset points", xytext=(0, 5), ha="center", fontsize=7)
    ax.axvline(1, color="black", linewidth=0.8)
    ax.set_xscale("log")
    ax.xaxis.set_major_formatter(ticker.FormatStrFormatter("%.3g"))
    ax.xaxis.set_minor_formatter(ticker.FormatStrFormatter("%.3g"))
    ax.tick_params(axis="x", which="minor", labelsize=6)
    ax.set_yticks(y, [label for label, *_ in rows], fontsize=7)
    ax.set_ylim(len(rows) - 0.5, -0.7)
    ax.grid(True, axis="x", which="both", alpha=0.3)


@drawn_once()
def forest_chart(run, family, cases, floor, folder):
    members = [c for c in cases if not c.is_baseline]
    rows = [(f"{c.variant} @ {c.group.split('@', 1)[-1]}", c.ratio, c.ratio_low, c.ratio_high, "") for c in members]
    fig, ax = plt.subplots(figsize=(9, 1.5 + 0.34 * len(rows)))
    forest(ax, rows, floor)
    ax.set_xlabel("time over the group's baseline (median of paired blocks, 95% CI); log scale")
    if floor:
        ax.legend(fontsize=7, loc="lower right")
    set_title(ax, run, f"{family}: every member against its group's baseline", cases)
    fig.tight_layout()
    return Chart("groups", save_figure(fig, folder / f"forest-{file_stem(family)}"),
                 f"{family}: each member's ratio to its group's baseline with its 95% CI; left of 1 is faster. "
                 "Green: the CI is below 1, red: above, grey: it holds 1; shaded: within compare's floor.")


def forest_charts(run, folder):
    floors = {f["family"]: f["floor"] for f in run.findings}
    charts, groups = [], groups_in_order(run)
    for family in sorted({c.family for c in run.cases}):
        cases = [c for cases in groups.values() for c in sorted(cases, key=lambda c: c.ratio) if c.family == family]
        if any(not c.is_baseline for c in cases):
            charts.append(forest_chart(run, family, cases, floors.get(family), folder))
    return charts


# ---------------------------------------------------------------- sweeps


@dataclass
class Sweep:
    axis: str
    kind: str  # chart name prefix and report section
    x_label: str
    x_of: object  # Case -> number on the x axis
    tick_of: object  # Case -> its label on the x axis
    fit_unit: str = ""  # when set: fit time = a + b*x and report b per this unit


def axis_number(case, axis):
    try:
        return float(case.axes[axis])
    except ValueError:
        raise ResultsError(f"{case.id}: key 'axes.{axis}' = '{case.axes[axis]}' is not a number") from None


SWEEPS = [
    Sweep("lights", "lights", "lights", lambda c: axis_number(c, "lights"), lambda c: c.axes["lights"], fit_unit="light"),
    # Pixels come from width and height, which every case carries, not from parsing "WxH".
    Sweep("size", "resolution", "pixels per frame", lambda c: c.width * c.height, lambda c: f"{c.width}x{c.height}"),
    Sweep("tessellation", "tessellation", "tessellation", lambda c: axis_number(c, "tessellation"), lambda c: c.axes["tessellation"]),
]


def sweep_series(cases, sweep):
    """{(family, scene, other axes): {variant: [(x, case)]}}, only where x takes 2+ values."""
    series = {}
    for c in cases:
        if sweep.axis not in c.axes:
            continue
        others = tuple(sorted((k, v) for k, v in c.axes.items() if k != sweep.axis))
        series.setdefault((c.family, c.scene, others), {}).setdefault(c.variant, []).append((sweep.x_of(c), c))
    kept = {}
    for key, lines in series.items():
        if len({x for points in lines.values() for x, _ in points}) >= 2:
            kept[key] = {v: sorted(points, key=lambda p: p[0]) for v, points in lines.items()}
    return kept


def fitted_line(points):
    """Least squares time = a + b*x (ns); None with fewer than 2 distinct x."""
    xs = np.array([x for x, _ in points], dtype=float)
    if len(set(xs)) < 2:
        return None
    b, a = np.polyfit(xs, [c.median_ns for _, c in points], 1)
    return a, b


def crossovers(fits, x_range):
    """Where two fitted lines cross inside the measured range: [(x, time ns, variant, variant)]."""
    found, names = [], sorted(fits)
    for i, p in enumerate(names):
        for q in names[i + 1:]:
            (a1, b1), (a2, b2) = fits[p], fits[q]
            if b1 == b2:
                continue
            x = (a2 - a1) / (b1 - b2)
            if x_range[0] <= x <= x_range[1]:
                found.append((x, a1 + b1 * x, p, q))
    return found


def draw_fits(ax, fits, x_range, colours, unit):
    """Dashed fitted lines, crossovers numbered on the chart and listed beside it:
    with several variants their names would not fit next to the points."""
    grid = np.geomspace(*x_range, 50)
    for variant, (a, b) in fits.items():
        t = a + b * grid
        ax.plot(grid[t > 0], ms(t[t > 0]), "--", color=colours[variant], linewidth=0.8)
    ax.plot([], [], "k--", linewidth=0.8, label=f"fit: time = a + b·{unit}s")
    found = sorted(crossovers(fits, x_range))
    for n, (x, t, _, _) in enumerate(found, 1):
        ax.plot([x], [ms(t)], "kX", markersize=7, label="crossover of two fits" if n == 1 else None)
        ax.annotate(str(n), (x, ms(t)), textcoords="offset points", xytext=(4, 4), fontsize=7, fontweight="bold")
    if found:
        listing = "\n".join(f"{n}: {p} = {q} at {x:.3g} {unit}s" for n, (x, _, p, q) in enumerate(found, 1))
        ax.text(1.02, 0.0, "crossovers\n" + listing, transform=ax.transAxes, fontsize=6.5, va="bottom")


def draw_sweep_lines(ax, lines, sweep, colours):
    """One line per variant with CI whiskers; returns the fits {variant: (a, b)} when the sweep asks for them."""
    fits = {}
    for variant, points in sorted(lines.items()):
        cs = [c for _, c in points]
        fit = fitted_line(points) if sweep.fit_unit else None
        label = variant
        if fit:
            fits[variant] = fit
            label += f": {duration_text(fit[1])} per {sweep.fit_unit}"
        ax.errorbar([x for x, _ in points], [ms(c.median_ns) for c in cs], yerr=ci_whiskers(cs),
                    marker="o", markersize=4, capsize=2, color=colours[variant], label=label)
    return fits


def sweep_axes(ax, lines, sweep):
    log_axes(ax)
    # Ticks at the measured values only: the sweep's points are what the reader looks up.
    ticks = {x: sweep.tick_of(c) for points in lines.values() for x, c in points}
    ax.set_xticks(sorted(ticks), [ticks[x] for x in sorted(ticks)])
    ax.xaxis.set_minor_locator(ticker.NullLocator())
    ax.set_xlabel(sweep.x_label)
    ax.set_ylabel("ms per frame (median, 95% CI)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))


@drawn_once()
def sweep_chart(run, sweep, key, lines, folder):
    family, scene, others = key
    fig, ax = plt.subplots(figsize=(10, 5))
    colours = {v: f"C{i % 10}" for i, v in enumerate(sorted(lines))}
    fits = draw_sweep_lines(ax, lines, sweep, colours)
    xs = [x for points in lines.values() for x, _ in points]
    if fits:
        draw_fits(ax, fits, (min(xs), max(xs)), colours, sweep.fit_unit)
    sweep_axes(ax, lines, sweep)
    name = f"{family}@{scene}" + "".join(f"/{k}={v}" for k, v in others)
    set_title(ax, run, f"{name}: time against {sweep.x_label}", [c for points in lines.values() for _, c in points])
    fig.tight_layout()
    caption = f"{name}: median ms/frame against {sweep.x_label}, log-log"
    if sweep.fit_unit:
        caption += (f"; dashed: least-squares time = a + b·N, b per {sweep.fit_unit} in the legend; "
                    "X: where two fits cross inside the measured range")
    return Chart(sweep.kind, save_figure(fig, folder / f"{sweep.kind}-{file_stem(name)}"), caption + ".")


def sweep_charts(run, folder, sweep):
    series = sweep_series(run.cases, sweep)
    if not series:
        print(f"skipped {sweep.kind} charts: no family sweeps axes.{sweep.axis} over two or more values")
    return [sweep_chart(run, sweep, key, lines, folder) for key, lines in sorted(series.items())]


# ---------------------------------------------------------------- time against error


def family_colours(run):
    families = sorted({c.family for c in run.cases})
    palette = plt.get_cmap("tab10" if len(families) <= 10 else "tab20")
    return {f: palette(i % palette.N) for i, f in enumerate(families)}


def draw_pareto_fronts(ax, run, error_of, colours):
    # litbench marks the front within each group (same family, scene and axes), so each group gets its own line.
    groups = {}
    for c in run.cases:
        if c.pareto:
            groups.setdefault(c.group, []).append(c)
    for cases in groups.values():
        cases.sort(key=lambda c: c.median_ns)
        ax.plot([ms(c.median_ns) for c in cases], [error_of(c) for c in cases], "-", color=colours[cases[0].family], linewidth=1)
    ax.plot([], [], "k-", linewidth=1, label="Pareto front (per group)")


@drawn_once(all_cases=True)
def error_chart(run, folder):
    if run.settings.get("reference") is False:
        print("skipped the time-against-error chart: the run was not scored against the reference")
        return []
    scored = [c for c in run.cases if math.isfinite(c.ref_max_abs)]
    if not scored:
        print("skipped the time-against-error chart: no case has a finite ref_max_abs")
        return []
    error_of = lambda c: max(c.ref_max_abs, ERROR_FLOOR)  # noqa: E731
    colours = family_colours(run)
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for family in sorted({c.family for c in scored}):
        cs = [c for c in scored if c.family == family]
        front = [c.pareto for c in cs]
        ax.scatter([ms(c.median_ns) for c in cs], [error_of(c) for c in cs], s=[36 if p else 18 for p in front],
                   color=colours[family], edgecolors=["black" if p else "none" for p in front], label=family, zorder=3)
        for c in cs:  # each point says which variant it is: the legend only says the family
            ax.annotate(c.variant.split("/")[-1], (ms(c.median_ns), error_of(c)), textcoords="offset points", xytext=(3, 2),
                        fontsize=5.5, color=colours[family])
    draw_pareto_fronts(ax, run, error_of, colours)
    clamped = sum(c.ref_max_abs < ERROR_FLOOR for c in scored)
    if clamped:
        ax.axhline(ERROR_FLOOR, color="grey", linestyle=":", linewidth=0.8)
        ax.text(0.01, 0.02, f"{clamped} case(s) with error below {ERROR_FLOOR:g} (0 included) drawn at {ERROR_FLOOR:g}",
                transform=ax.transAxes, fontsize=7, color="grey")
    log_axes(ax)
    ax.set_xlabel("ms per frame (median)")
    ax.set_ylabel("max |variant − float64 reference|")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
    set_title(ax, run, "Run time against error (edged: on its group's Pareto front)", scored)
    fig.tight_layout()
    return [Chart("error", save_figure(fig, folder / "time-vs-error"),
                  "Every case: median time against its largest absolute error from the float64 reference; "
                  "lines join each group's Pareto front (no other variant faster and more accurate).")]


# ---------------------------------------------------------------- precision against measuring time


@drawn_once()
def precision_chart(run, family, cases, folder):
    fig, ax = plt.subplots(figsize=(9, 5))
    for c in cases:
        # The first point is often 0 (two samples): no place on a log axis.
        points = [(s, 100 * w) for s, w in c.noise_history if w > 0 and math.isfinite(w)]
        if points:
            ax.plot(*zip(*points), marker=".", markersize=3, linewidth=1, label=c.id)
    target = run.settings.get("max_noise")
    if isinstance(target, (int, float)) and target > 0:
        ax.axhline(100 * target, color="black", linestyle="--", linewidth=1, label=f"target ±{100 * target:g}%")
    log_axes(ax, x=False)
    ax.set_xlabel("measuring time, s")
    ax.set_ylabel("95% CI half-width of the median, % of it")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1), ncol=1 + len(cases) // 24)
    set_title(ax, run, f"{family}: precision against measuring time", cases)
    fig.tight_layout()
    return Chart("precision", save_figure(fig, folder / f"precision-{file_stem(family)}"),
                 f"{family}: how each case's relative CI half-width shrank as it was measured; dashed: the run's --max-noise.")


def precision_charts(run, folder):
    with_history = [c for c in run.cases if any(w > 0 for _, w in c.noise_history)]
    if not with_history:
        print("skipped precision charts: no case has a noise_history")
        return []
    if not isinstance(run.settings.get("max_noise"), (int, float)):
        print("precision charts: context.settings.max_noise missing, drawn without the target line")
    families = sorted({c.family for c in with_history})
    return [precision_chart(run, f, [c for c in with_history if c.family == f], folder) for f in families]


# ---------------------------------------------------------------- the report


DETAIL_SECTIONS = [  # report section -> heading; also the order of the charts
    ("groups", "Time per variant, per group"),
    ("lights", "Light-count sweeps"),
    ("resolution", "Resolution sweeps"),
    ("tessellation", "Tessellation sweeps"),
    ("error", "Run time against error"),
]
APPENDIX_SECTIONS = [("precision", "Precision against measuring time")]

STYLE = """
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1400px; }
table { border-collapse: collapse; font-size: 0.85em; margin-bottom: 1em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
tr.noisy td { background: #fff3e0; }
figure { display: inline-block; margin: 0.5em; vertical-align: top; }
figure.chart { width: 640px; max-width: 100%; }
figure.chart img { width: 100%; border: 1px solid #eee; }
figure.frame { margin: 0.2em; }
figure.frame img { width: 192px; image-rendering: pixelated; border: 1px solid #ddd; }
.case { margin: 0 1.5em 1em 0; }
.case p { font-size: 0.85em; margin: 0; font-weight: bold; }
figcaption { font-size: 0.8em; max-width: 60em; }
h1 { font-size: 1.3em; margin: 0 0 0.3em; }
h2 { margin: 0.6em 0 0.4em; }
#findings { font-size: 0.8em; line-height: 1.2; }
#findings td, #findings th { padding: 0.1em 0.4em; }
#findings td.num { white-space: nowrap; }
#findings td:nth-last-child(-n+2) { max-width: 24em; }
p.legend, p.self-test { font-size: 0.85em; margin: 0.3em 0; }
.grid { display: flex; flex-wrap: wrap; }
"""

# The one script: it lets a headless browser (tests/report_test.cpp) say whether every
# image really loaded and where the findings table sits. The report reads the same without it.
IMAGE_CHECK = """
window.addEventListener("load", function () {
  var findings = document.getElementById("findings");
  if (findings) {
    var box = findings.getBoundingClientRect();
    document.getElementById("layout-check").textContent = "findings table from " + Math.round(box.top + window.scrollY) +
      " to " + Math.round(box.bottom + window.scrollY) + " px of a " + window.innerWidth + "x" + window.innerHeight +
      " window; " + findings.querySelectorAll("th.family").length + " families";
  }
  var images = Array.prototype.slice.call(document.images);
  var broken = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); });
  var loaded = images.length - broken.length;
  document.body.dataset.imagesLoaded = loaded + "/" + images.length;
  document.getElementById("image-check").textContent = broken.length === 0
    ? "all " + loaded + " images loaded"
    : loaded + " of " + images.length + " images loaded; broken: " +
      broken.map(function (i) { return i.getAttribute("src"); }).join(", ");
});
"""


def e(value):
    return html.escape(str(value))


def href(folder, path):
    return quote(Path(path).relative_to(folder).as_posix())


# What a reader checks first leads; any other key the run wrote follows, so new ones show up unasked.
CONTEXT_FIRST = ("gl_renderer", "gl_version", "egl_device", "size", "date", "timer", "settings", "accounting")


def device_and_settings(context):
    ordered = {k: context[k] for k in CONTEXT_FIRST if k in context}
    ordered.update({k: v for k, v in context.items() if k not in ordered})
    return context_table(ordered)


def context_table(value):
    """Nested objects as nested tables, lists one item a line, numbers formatted, nothing printed as None."""
    if isinstance(value, dict):
        rows = "".join(f"<tr><th>{e(k)}</th><td>{context_table(v)}</td></tr>" for k, v in value.items())
        return f"<table>{rows}</table>" if rows else "none"
    if value and isinstance(value, list) and all(isinstance(v, dict) for v in value):
        return records_table(value)
    if value and isinstance(value, list) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        return ", ".join(num(v) for v in value)
    if isinstance(value, list):
        return "<br>".join(context_table(v) for v in sorted(value, key=lambda v: natural_key(str(v)))) if value else "none"
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        return num(value)
    return e(value)


def records_table(records):
    """A list of objects (merged_from, skipped) as one table, a row each."""
    keys = list(dict.fromkeys(k for r in records for k in r))
    head = "".join(f"<th>{e(k)}</th>" for k in keys)
    rows = "".join("<tr>" + "".join(f"<td>{context_table(r.get(k, ''))}</td>" for k in keys) + "</tr>" for r in records)
    return f"<table><tr>{head}</tr>{rows}</table>"


def num(value):
    """Every number the report prints: three significant figures, powers of ten outside [0.001, 10^6), ∞ for infinity."""
    if isinstance(value, bool) or not isinstance(value, (int, float, type(None))):
        return e(value)
    if value is None or math.isinf(value):
        return "∞"  # litbench writes infinity as null
    if isinstance(value, int) or value == 0:
        return str(value)
    if math.isnan(value):
        return "–"
    if not 1e-3 <= abs(value) < 1e6:
        mantissa, exponent = f"{value:.2e}".split("e")
        return f"{mantissa}×10<sup>{int(exponent)}</sup>"
    digits = max(0, 2 - math.floor(math.log10(abs(value))))
    return f"{float(f'{value:.3g}'):.{digits}f}"


def interval(value, low, high):
    return f"{num(value)} [{num(low)}, {num(high)}]"


def natural_key(text):
    """Axis values and the groups named by them ordered as numbers: lights=1, 8, 32, not 1, 32, 8."""
    return [(0, float(part), "") if part.replace(".", "", 1).isdigit() else (1, 0.0, part)
            for part in re.split(r"(\d+(?:\.\d+)?)", text) if part]


def percent(c):
    return 100 * (c.ci_high_ns - c.ci_low_ns) / 2 / c.median_ns if c.median_ns else math.nan


FINDINGS_HEAD = ["family", "where", "recommended", "ratio [95% CI]", "vs", "verdict", "ref p99", "ref max", "stress",
                 "why", "not recommended"]


def finding_cells(f):
    """One finding as (html, is_number) cells, in FINDINGS_HEAD's order (the names `litbench run` prints)."""
    if not f["recommended"]:
        return [(e(f["where"]), False), ("none", False)] + [("–", False)] * 7 + [(e(f["passed_over"]), False)]
    same = f["recommended"] == f["against"]
    ratio = "1 (baseline)" if same else interval(f["ratio"], f["ratio_low"], f["ratio_high"])
    if not same and len(f["groups"]) > 1 and f["ratio_min"] != f["ratio_max"]:
        ratio += f"<br><small>{num(f['ratio_min'])} to {num(f['ratio_max'])} over {len(f['groups'])} groups</small>"
    verdict = "–" if same else f"<strong>{e(f['verdict'])}</strong> <small>(floor {num(100 * f['floor'])}%)</small>"
    stress = e(f["stress"] or "not run") + (f" <small>({e(f['stress_case'])})</small>" if f["stress_case"] else "")
    error = (lambda v: num(v)) if f["scored"] else (lambda v: "not scored")
    return [(e(f["where"]), False), (f"<strong>{e(f['recommended'])}</strong>", False), (ratio, True), (e(f["against"]), False),
            (verdict, False), (error(f["ref_p99_abs"]), True), (error(f["ref_max_abs"]), True), (stress, False),
            (e(f["why"]), False), (e(f["passed_over"]) or "–", False)]


def findings_table(run):
    if not run.findings:
        return ("<p>No findings in this results file (written before litbench computed them): "
                "<code>litbench chart DIR</code> computes them.</p>")
    rows = []
    by_family = {}
    for f in run.findings:
        by_family.setdefault(f["family"], []).append(f)
    for family, findings in by_family.items():
        # One row per family: a family whose answer changes along an axis spans several lines of that row.
        span = f' rowspan="{len(findings)}"' if len(findings) > 1 else ""
        for i, f in enumerate(findings):
            cells = "".join(f'<td class="num">{t}</td>' if n else f"<td>{t}</td>" for t, n in finding_cells(f))
            head = f'<th class="family"{span}>{e(family)}</th>' if i == 0 else ""
            rows.append(f"<tr>{head}{cells}</tr>")
    head = "".join(f"<th>{e(h)}</th>" for h in FINDINGS_HEAD)
    return (f'<table id="findings"><thead><tr>{head}</tr></thead><tbody>{"".join(rows)}</tbody></table>'
            f"<p class=\"legend\"><small>{FINDINGS_LEGEND}</small></p>")


FINDINGS_LEGEND = ("Recommended: the fastest member whose image the family's declared relations allow and that no stress case "
                   "found worse than the baseline. ratio: its time over the one in “vs”, the median of paired blocks with its "
                   "95% CI. FASTER or SLOWER: the CI excludes 1 and the change is over the floor; SAME: under the floor, the CI "
                   "within twice it; UNSURE: neither. ref p99 and ref max: its error against the float64 reference. stress: "
                   "its worst verdict in <code>litbench stress</code>.")

GROUP_HEAD = ["variant", "ms/frame", "±CI %", "ratio [95% CI]", "vs anchor", "samples", "visits", "stop", "ref p99", "ref max", "front",
              "why"]


def group_row(c):
    """One case as (html, is_number) cells, in GROUP_HEAD's order."""
    baseline = " <small>(baseline)</small>" if c.is_baseline else ""
    return [(e(c.variant) + baseline, False), (num(ms(c.median_ns)), True), (num(percent(c)), True),
            (interval(c.ratio, c.ratio_low, c.ratio_high), True), (num(c.anchor_ratio) if c.anchor_ratio else "–", True),
            (str(c.sample_count), True), (str(c.visits), True), (e(c.stop_reason), False), (num(c.ref_p99_abs), True),
            (num(c.ref_max_abs), True), ("★" if c.pareto else "", False), (f"<small>{e(c.why)}</small>", False)]


def groups_in_order(run):
    """{group: its cases}, groups by family, scene and axis values as numbers."""
    groups = {}
    for c in sorted(run.cases, key=lambda c: (c.family, c.scene, natural_key(c.axes_text))):
        groups.setdefault(c.group, []).append(c)
    return groups


def group_tables(run):
    """Per group, its members fastest first."""
    head = "".join(f"<th>{e(h)}</th>" for h in GROUP_HEAD)
    parts = []
    for group, cases in groups_in_order(run).items():
        rows = []
        for c in sorted(cases, key=lambda c: c.ratio):
            cells = "".join(f'<td class="num">{text}</td>' if number else f"<td>{text}</td>" for text, number in group_row(c))
            # A CI wider than the run asked for: the row says so before its numbers are trusted.
            rows.append(f'<tr class="noisy">{cells}</tr>' if c.noisy else f"<tr>{cells}</tr>")
        parts.append(f"<h3>{e(group)}</h3><table><tr>{head}</tr>{''.join(rows)}</table>")
    return ("".join(parts) + "<p><small>Sorted by ratio to the group's baseline. Shaded: noisier than the run's precision "
            "target (noisy). ★: on its group's Pareto front (no member both faster and more accurate). why: against the "
            "baseline, the fragment shader invocations counted and the fragment stage's static instruction mix (optimised "
            "SPIR-V).</small></p>")


def chart_figure(folder, c):
    svg = href(folder, c.png.with_suffix(".svg"))
    return (f'<figure class="chart"><a href="{svg}"><img src="{href(folder, c.png)}" alt="{e(c.caption)}"></a>'
            f'<figcaption>{e(c.caption)} (<a href="{svg}">SVG</a>)</figcaption></figure>')


def chart_sections(folder, charts, sections):
    parts = []
    for kind, heading in sections:
        figures = [chart_figure(folder, c) for c in charts if c.kind == kind]
        if figures:
            parts.append(f"<h2>{e(heading)}</h2>" + "".join(figures))
    return "".join(parts)


# compare/evidence.hpp names a heatmap <stem>--vs--<other>.heat-<scale>.png.
REFERENCE_HEATMAP = "--vs--reference.heat-"


def heat_scale(heatmap, stem):
    return heatmap.name[len(stem) + len(REFERENCE_HEATMAP):-len(".png")]


def case_images(folder, case):
    """The case's frame beside its heatmaps against the reference (litbench run --images), or "" if none was written."""
    stem = file_stem(case.id)
    images = folder / "images"
    frame = images / f"{stem}.png"
    heatmaps = sorted(Path(p) for p in glob.glob(str(images / f"{glob.escape(stem)}{REFERENCE_HEATMAP}*.png")))
    figures = []
    if frame.is_file():
        figures.append(f'<figure class="frame"><img src="{href(folder, frame)}" alt="{e(case.id)}"><figcaption>image</figcaption></figure>')
    for h in heatmaps:
        figures.append(f'<figure class="frame"><img src="{href(folder, h)}" alt="{e(case.id)} heatmap">'
                       f"<figcaption>|image − reference|, full scale {num(float(heat_scale(h, stem)))}</figcaption></figure>")
    if not figures:
        return ""
    return f'<div class="case"><div>{"".join(figures)}</div><p>{e(case.id)}</p></div>'


def image_sections(folder, run):
    parts = []
    for family in sorted({c.family for c in run.cases}):
        blocks = "".join(case_images(folder, c) for c in run.cases if c.family == family)
        if blocks:
            parts.append(f'<h3>{e(family)}</h3><div class="grid">{blocks}</div>')
    if not parts:
        return "<p>No images: run with <code>--images</code> to see each variant next to its heatmap.</p>"
    return "".join(parts)


@dataclass
class StressRun:
    cases: list
    scores: list
    variants: list


def read_stress(folder):
    """`litbench stress` results kept beside the run (the main job writes both), or None."""
    file = folder / "stress.json"
    if not file.is_file():
        return None
    stress = read_json(file)
    where = str(file)
    return StressRun(required(stress, "cases", "array", where), required(stress, "scores", "array", where),
                     required(stress, "variants", "array", where))


VERDICT_COLOURS = {"robust": "#4daf4a", "fragile": "#ff9f1c", "broken": "#d7263d", "skipped": "#bbbbbb"}


@drawn_once()
def stress_chart(stress, folder):
    """Every variant against every case it ran on, coloured by verdict: where each formulation breaks."""
    variants = sorted({s["variant"] for s in stress.scores})
    cases = [c["name"] for c in stress.cases]
    verdicts = {(s["variant"], s["case"]): s["verdict"] for s in stress.scores}
    fig, ax = plt.subplots(figsize=(2 + 0.32 * len(cases), 1.2 + 0.26 * len(variants)))
    for y, variant in enumerate(variants):
        for x, case in enumerate(cases):
            verdict = verdicts.get((variant, case))
            if verdict:
                ax.add_patch(matplotlib.patches.Rectangle((x, y), 0.92, 0.92, color=VERDICT_COLOURS.get(verdict, "#000000")))
    ax.set_xlim(0, len(cases))
    ax.set_ylim(len(variants), 0)
    ax.set_xticks([x + 0.46 for x in range(len(cases))], cases, rotation=90, fontsize=7)
    ax.set_yticks([y + 0.46 for y in range(len(variants))], variants, fontsize=7)
    ax.tick_params(length=0)
    for spine in ax.spines.values():
        spine.set_visible(False)
    handles = [matplotlib.patches.Patch(color=c, label=v) for v, c in VERDICT_COLOURS.items()]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=7, frameon=False)
    ax.set_title("Stress verdicts per variant and case (blank: the case does not apply)", fontsize=9)
    fig.tight_layout()
    return [Chart("stress", save_figure(fig, folder / "stress-verdicts"),
                  "Stress verdicts: green robust, orange fragile, red broken, grey skipped.")]


def stress_section(folder, stress, charts):
    if stress is None:
        return ""
    scores = stress.scores
    summary = records_table([{k: v.get(k, "") for k in ("variant", "worst", "worst_case", "robust", "fragile", "broken", "skipped")}
                             for v in stress.variants])
    keys = ("case", "variant", "verdict", "nan", "inf", "max_error", "p99_error", "jitter_changed_pixels", "jitter_off_edge_pixels", "reason")
    failing = [{k: s.get(k, "") for k in keys} for s in scores if s.get("verdict") not in ("robust", "skipped")]
    figures = "".join(chart_figure(folder, c) for c in charts if c.kind == "stress")
    return (f"<h2>Numerical stress</h2><p>{len(stress.cases)} stress cases, {len(scores)} variant × case scores "
            f"(<code>litbench stress</code>).</p>{figures}<p>Per variant, its worst verdict and the case that gave it:</p>{summary}"
            f"<h3>What is not robust</h3>{records_table(failing) if failing else '<p>Nothing: every variant was robust.</p>'}")


def self_test_paragraph(context):
    """The run's own honesty, measured: byte-identical copies it called different (run --aa)."""
    t = context.get("self_test")
    if not isinstance(t, dict) or not t.get("pairs"):
        return ("<p class=\"self-test\">No A/A self-test in this run (<code>run --aa</code> measures byte-identical copies "
                "of baselines): its false-positive rate on this machine is unknown.</p>")
    return (f'<p class="self-test"><strong>Measured on this machine: {t["called_different"]} of {t["pairs"]} identical pairs '
            f'called different</strong> (95% CI of the ratio excludes 1; worst |ratio − 1| {100 * t["worst"]:.1f}%). '
            "At 95% confidence about 1 in 20 would be by chance.</p>")


def report_html(folder, run, charts, stress):
    title = f"litbench: {run.device} · {sizes_text(run, run.cases)}"
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{e(title)}</title>
<style>{STYLE}</style><script>{IMAGE_CHECK}</script></head>
<body>
<h1>{e(title)}</h1>
<h2>Findings</h2>
{findings_table(run)}
{self_test_paragraph(run.context)}
<h2>Per group, fastest first</h2>
{group_tables(run)}
{chart_sections(folder, charts, DETAIL_SECTIONS)}
{stress_section(folder, stress, charts)}
<h2>Images and heatmaps against the float64 reference</h2>
{image_sections(folder, run)}
<h2>Appendix</h2>
{chart_sections(folder, charts, APPENDIX_SECTIONS)}
<h2>Device and settings</h2>
{device_and_settings(run.context)}
<p id="image-check">image check not run (it needs JavaScript; the report does not)</p>
<p id="layout-check"></p>
</body></html>
"""


def write_text(file, text):
    def write(temporary):
        with open(temporary, "w", encoding="utf-8") as f:
            f.write(text)

    replace_atomically(file, write)


def report(folder, cache=None):
    global STORE
    STORE = ChartStore(cache)
    folder = Path(folder)
    if not folder.is_dir():
        raise ResultsError(f"{folder}: {'not a folder' if folder.exists() else 'no such folder'} (give the results folder holding results.json)")
    run = read_run(folder)
    charts_folder = folder / "charts"
    charts = forest_charts(run, charts_folder)
    charts += error_chart(run, charts_folder)
    charts += precision_charts(run, charts_folder)
    for sweep in SWEEPS:
        charts += sweep_charts(run, charts_folder, sweep)
    stress = read_stress(folder)
    if stress is not None:
        charts += stress_chart(stress, charts_folder)
    write_text(folder / "report.html", report_html(folder, run, charts, stress))
    reused = f" ({STORE.reused} unchanged, copied from {STORE.folder})" if STORE.folder else ""
    print(f"wrote {len(charts)} charts (PNG and SVG) into {charts_folder}{reused}, and {folder / 'report.html'}")


# ---------------------------------------------------------------- compare mode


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


# ---------------------------------------------------------------- main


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
