"""What every chart module shares: matplotlib imported on first use, files
written atomically, titles and axes, and the store of charts drawn before."""

import dataclasses
import functools
import hashlib
import importlib
import json
import math
import os
import re
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from results_reader import Run


class LazyModule:
    """A module imported when first used: matplotlib takes about a second to
    import, and a rerun whose charts are all in the store draws nothing."""

    def __init__(self, name):
        self._name = name

    def __getattr__(self, attribute):  # every attribute but _name
        load_matplotlib()
        return getattr(importlib.import_module(self._name), attribute)


matplotlib, plt, ticker, np = (LazyModule(name) for name in ("matplotlib", "matplotlib.pyplot", "matplotlib.ticker", "numpy"))


@functools.cache
def load_matplotlib():
    """matplotlib once, headless, writing the same SVG bytes for the same input."""
    import matplotlib as mpl
    mpl.use("Agg")  # no display: charts are files
    import matplotlib.patches  # noqa: F401  (stress_chart's rectangles)
    mpl.rcParams["svg.hashsalt"] = "litbench"  # no timestamp, fixed element ids


def under_a_decade(axis):
    """Whether a log axis spans less than a factor of ten (6 to 16 ms, say), where a log
    locator marks only 10 and its minor ticks stop at 9: such an axis gets round ticks."""
    low, high = sorted(axis.get_view_interval())
    return low > 0 and high / low < 10


@functools.cache
def plain_log_formatter_class():
    class PlainLog(ticker.LogFormatter):
        """Log ticks labelled 0.1, 2, 50 rather than 1e-01 or 5x10^1: times and percentages read as numbers.
        LogFormatter still decides which minor ticks get a label (all on short axes, none on long ones);
        every tick on an axis under a decade."""

        def __call__(self, x, pos=None):
            return self._num_to_string(x, 0, 0) if under_a_decade(self.axis) else super().__call__(x, pos)

        def _num_to_string(self, x, vmin, vmax):
            return f"{x:.4g}"

    return PlainLog


@functools.cache
def decade_or_round_locator_class():
    class DecadeOrRound(ticker.Locator):
        """matplotlib's log ticks (decades, and minor ticks between them), but about eight
        round, evenly spaced ones and no minor ticks on an axis under a decade."""

        def __init__(self, minor):
            self.minor = minor

        def __call__(self):
            if under_a_decade(self.axis):
                low, high = sorted(self.axis.get_view_interval())
                return [] if self.minor else ticker.MaxNLocator(nbins=8, steps=[1, 2, 2.5, 5, 10]).tick_values(low, high)
            decades = ticker.LogLocator(subs="auto" if self.minor else (1.0,))
            decades.set_axis(self.axis)
            return decades()

    return DecadeOrRound


@functools.cache
def distinct_formatter_class():
    class Distinct(ticker.Formatter):
        """Tick labels with the fewest significant digits (3 at least) that tell every tick apart:
        0.995, 1, 1.005 rather than 1, 1, 1.01 on a narrow ratio axis."""

        def format_ticks(self, values):
            for digits in range(3, 10):
                labels = [f"{v:.{digits}g}" for v in values]
                if len(set(labels)) == len(labels):
                    break
            return labels

        def __call__(self, x, pos=None):
            return f"{x:.3g}"

    return Distinct


def ratio_ticks(axis):
    """A log ratio axis labelled so that no two ticks read alike. Narrower than a factor of 4 (most
    ratio axes: 0.9 to 1.1), log spacing is nearly even, so a plain locator picks round ratios and
    minor ticks go unlabelled; wider, decades and their minor ticks are labelled."""
    low, high = axis.get_view_interval()
    if high < 4 * low:
        axis.set_major_locator(ticker.MaxNLocator(nbins=6, steps=[1, 2, 2.5, 5, 10]))
        axis.set_minor_formatter(ticker.NullFormatter())
    else:
        axis.set_minor_formatter(distinct_formatter_class()())
    axis.set_major_formatter(distinct_formatter_class()())


SAVE_METADATA = {"png": {"Software": None}, "svg": {"Date": None}}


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


def write_text(file, text):
    def write(temporary):
        with open(temporary, "w", encoding="utf-8") as f:
            f.write(text)

    replace_atomically(file, write)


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


def frame_time_axes(ax, x_label):
    """The axes of a chart of time per frame against `x_label`: labels, grid, the legend beside them."""
    ax.set_xlabel(x_label)
    ax.set_ylabel("ms per frame (median, 95% CI)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))


def log_axes(ax, x=True, y=True):
    for on, axis, set_scale in ((x, ax.xaxis, ax.set_xscale), (y, ax.yaxis, ax.set_yscale)):
        if on:
            set_scale("log")
            axis.set_major_locator(decade_or_round_locator_class()(minor=False))
            axis.set_minor_locator(decade_or_round_locator_class()(minor=True))
            axis.set_major_formatter(plain_log_formatter_class()())
            axis.set_minor_formatter(plain_log_formatter_class()(labelOnlyBase=False, minor_thresholds=(2, 0.5)))


@dataclass
class Chart:
    kind: str  # the report's section
    png: Path
    caption: str


# What the chart functions read of run.context (titles, the noise target line).
CHARTED_CONTEXT = ("gl_renderer", "gl_version", "size", "settings")


class ChartStore:
    """Charts drawn before, kept under CACHE/charts/<digest>/ with their kinds and captions.
    The digest covers this script's source, the chart function's name and every
    input it draws from, so an edit of either draws the chart afresh."""

    def __init__(self, cache):
        self.folder = Path(cache) / "charts" if cache else None
        # Every module of the charts: a change to any may change what a chart draws.
        self.script = hashlib.sha256(b"".join(p.read_bytes() for p in sorted(Path(__file__).parent.glob("*.py")))).hexdigest()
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
    ratio_ticks(ax.xaxis)
    ax.tick_params(axis="x", which="minor", labelsize=6)
    ax.set_yticks(y, [label for label, *_ in rows], fontsize=7)
    ax.set_ylim(len(rows) - 0.5, -0.7)
    ax.grid(True, axis="x", which="both", alpha=0.3)


def groups_in_order(run):
    """{group: its cases}, groups by family, scene and axis values as numbers."""
    groups = {}
    for c in sorted(run.cases, key=lambda c: (c.family, c.scene, natural_key(c.axes_text))):
        groups.setdefault(c.group, []).append(c)
    return groups


def natural_key(text):
    """Axis values and the groups named by them ordered as numbers: lights=1, 8, 32, not 1, 32, 8."""
    return [(0, float(part), "") if part.replace(".", "", 1).isdigit() else (1, 0.0, part)
            for part in re.split(r"(\d+(?:\.\d+)?)", text) if part]
