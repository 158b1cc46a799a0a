"""Time against a swept axis (lights, resolution, tessellation), a line per variant."""

from dataclasses import dataclass

from drawing import (Chart, ci_whiskers, drawn_once, duration_text, file_stem, frame_time_axes, log_axes, ms, np, plt,
                     save_figure, set_title, ticker)
from results_reader import ResultsError


@dataclass
class Sweep:
    axis: str
    kind: str  # chart name prefix and report section
    x_label: str
    x_of: object  # Case -> number on the x axis
    tick_of: object  # Case -> its label on the x axis
    model_lines: bool = False  # draw the cost model's line per variant (results' light_sweeps)


def axis_number(case, axis):
    try:
        return float(case.axes[axis])
    except ValueError:
        raise ResultsError(f"{case.id}: key 'axes.{axis}' = '{case.axes[axis]}' is not a number") from None


SWEEPS = [
    Sweep("lights", "lights", "lights", lambda c: axis_number(c, "lights"), lambda c: c.axes["lights"], model_lines=True),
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


def model_of(run, key):
    """The cost model's lines for a series (family, scene, other axes), or None."""
    family, scene, others = key
    for sweep in run.light_sweeps:
        if (sweep["family"], sweep["scene"], sweep["axes"]) == (family, scene, dict(others)):
            return sweep
    return None


def draw_band(ax, line, colour):
    """The line's 95% interval at the light counts litbench gives (none in older results)."""
    band = line["band"]
    if band:
        ax.fill_between([p["lights"] for p in band], [ms(p["low"]) for p in band], [ms(p["high"]) for p in band],
                        color=colour, alpha=0.15, linewidth=0)


def draw_model(ax, model, colours):
    """The model's dashed line per variant over the measured light counts with its band, and the crossovers
    litbench found (where two lines' intervals are apart at both ends), numbered on the chart with the light counts
    where the intervals overlap as a bar, and listed beside it: with several variants their names would not fit
    next to the points."""
    grid = np.geomspace(max(model["fewest_lights"], 1), model["most_lights"], 50)
    for line in model["lines"]:
        t = line["fixed_ns"] + line["per_light_ns"] * grid
        ax.plot(grid[t > 0], ms(t[t > 0]), "--", color=colours.get(line["variant"], "grey"), linewidth=0.8)
        draw_band(ax, line, colours.get(line["variant"], "grey"))
    ax.plot([], [], "k--", linewidth=0.8, label="cost model: time = a + b·lights, shaded: its 95% CI")
    found = model["crossovers"]
    for n, x in enumerate(found, 1):
        at = (x["lights"], ms(x["time_ns"]))
        ax.errorbar([at[0]], [at[1]], xerr=[[x["lights"] - x["lights_low"]], [x["lights_high"] - x["lights"]]], fmt="kX",
                    markersize=7, capsize=3, label="crossover: the lines' CIs apart at both ends (bar: where they overlap)"
                    if n == 1 else None)
        ax.annotate(str(n), at, textcoords="offset points", xytext=(4, 4), fontsize=7, fontweight="bold")
    if found:
        listing = "\n".join(f"{n}: {x['a']} = {x['b']} at {x['lights']:.3g} lights [{x['lights_low']:.3g}, {x['lights_high']:.3g}]"
                            for n, x in enumerate(found, 1))
        ax.text(1.02, 0.0, "crossovers\n" + listing, transform=ax.transAxes, fontsize=6.5, va="bottom")


def draw_sweep_lines(ax, lines, colours, model):
    """One line per variant with CI whiskers, its per-light cost from the model in the legend."""
    per_light = {line["variant"]: line for line in model["lines"]} if model else {}
    for variant, points in sorted(lines.items()):
        cs = [c for _, c in points]
        label = variant
        if variant in per_light:
            line = per_light[variant]
            label += (f": {duration_text(line['per_light_ns'])} per light "
                      f"[{duration_text(line['per_light_low'])}, {duration_text(line['per_light_high'])}]")
        ax.errorbar([x for x, _ in points], [ms(c.median_ns) for c in cs], yerr=ci_whiskers(cs),
                    marker="o", markersize=4, capsize=2, color=colours[variant], label=label)


def sweep_axes(ax, lines, sweep):
    log_axes(ax)
    # Ticks at the measured values only: the sweep's points are what the reader looks up.
    ticks = {x: sweep.tick_of(c) for points in lines.values() for x, c in points}
    ax.set_xticks(sorted(ticks), [ticks[x] for x in sorted(ticks)])
    ax.xaxis.set_minor_locator(ticker.NullLocator())
    frame_time_axes(ax, sweep.x_label)


@drawn_once()
def sweep_chart(run, sweep, key, lines, model, folder):
    family, scene, others = key
    fig, ax = plt.subplots(figsize=(10, 5))
    colours = {v: f"C{i % 10}" for i, v in enumerate(sorted(lines))}
    draw_sweep_lines(ax, lines, colours, model)
    if model:
        draw_model(ax, model, colours)
    sweep_axes(ax, lines, sweep)
    name = f"{family}@{scene}" + "".join(f"/{k}={v}" for k, v in others)
    set_title(ax, run, f"{name}: time against {sweep.x_label}", [c for points in lines.values() for _, c in points])
    fig.tight_layout()
    caption = f"{name}: median ms/frame against {sweep.x_label}, log-log"
    if model:
        caption += ("; dashed: the cost model's time = a + b·lights (litbench's fit of the counted fragments, on times "
                    "relative to the anchor where the run has one, so a point may sit off its line by the drift "
                    "between groups; b with its 95% CI in the legend; none for a variant that compiles its light count "
                    "in, whose counts are different codes, or culls lights per draw, whose shaded lights are no line in "
                    "those drawn), shaded: the line's 95% CI; X: where two lines cross, drawn only where their CIs "
                    "are apart at the fewest and the most lights, one below and the other above, its bar the light "
                    "counts where the CIs overlap")
    return Chart(sweep.kind, save_figure(fig, folder / f"{sweep.kind}-{file_stem(name)}"), caption + ".")


def sweep_charts(run, folder, sweep):
    series = sweep_series(run.cases, sweep)
    if not series:
        print(f"skipped {sweep.kind} charts: no family sweeps axes.{sweep.axis} over two or more values")
    return [sweep_chart(run, sweep, key, lines, model_of(run, key) if sweep.model_lines else None, folder)
            for key, lines in sorted(series.items())]
