"""Time against a swept axis (lights, resolution, tessellation), a line per variant."""

from dataclasses import dataclass

from drawing import Chart, ci_whiskers, drawn_once, duration_text, file_stem, log_axes, ms, np, plt, save_figure, set_title, ticker
from results_reader import ResultsError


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
