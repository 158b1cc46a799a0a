"""Per family, one panel per group: the distribution of each member's sample
times, so a variant with rare long frames shows where its median does not.

Each sample is the mean time per frame of a batch of frames (results.json's
frames_per_sample), pooled over the case's visits; p50, p90 and p99 with their
95% intervals are litbench's (bench/results/frame_times.hpp), drawn where a case
carries them. This module only sorts the samples to draw them.
"""

import math
from dataclasses import dataclass

from drawing import Chart, drawn_once, file_stem, groups_in_order, log_axes, ms, plt, save_figure, set_title, ticker

LEVELS = ((0.50, "p50", "o"), (0.90, "p90", "s"), (0.99, "p99", "^"))
PANEL_COLUMNS = 3
Y_TICKS = (0.01, 0.1, 0.5, 0.9, 0.99)


def plotting_positions(n):
    """(i - 1/2) / n for i = 1..n, the sorted samples' heights: strictly between 0 and 1, which a logit axis cannot show."""
    return [(i + 0.5) / n for i in range(n)]


@dataclass
class Distribution:
    """What the chart draws of a case, and so all its cache digest covers: a
    case whose median alone moved redraws nothing here."""
    variant: str
    width: int
    height: int
    samples_ns: list
    marks: dict  # "p50" -> [value, low, high] as results.json gives them, low and high None without an interval


def distribution_of(case):
    marks = {name: [getattr(case, f"{name}_ns"), getattr(case, f"{name}_low_ns", None), getattr(case, f"{name}_high_ns", None)]
             for _, name, _ in LEVELS if getattr(case, f"{name}_ns", None) is not None}
    return Distribution(case.variant, case.width, case.height, case.samples_ns, marks)


def draw_marks(ax, distribution, colour):
    """litbench's percentiles on the member's curve, with their intervals as horizontal bars where they have one."""
    for level, name, marker in LEVELS:
        if name not in distribution.marks:
            continue
        value, low, high = distribution.marks[name]
        if low is not None and high is not None:
            ax.plot([ms(low), ms(high)], [level, level], color=colour, linewidth=3, alpha=0.35, solid_capstyle="butt")
        ax.plot([ms(value)], [level], marker=marker, color=colour, markeredgecolor="black", markersize=5, linestyle="none")


def draw_group(ax, group, members):
    for i, d in enumerate(sorted(members, key=lambda d: d.variant)):
        colour = f"C{i % 10}"
        times = sorted(ms(t) for t in d.samples_ns)
        ax.step(times, plotting_positions(len(times)), where="post", color=colour, linewidth=1,
                label=f"{d.variant} ({len(times)})")
        draw_marks(ax, d, colour)
    ax.set_yscale("logit")
    ax.set_yticks(Y_TICKS, [f"{y:g}" for y in Y_TICKS])
    ax.yaxis.set_minor_locator(ticker.NullLocator())
    log_axes(ax, y=False)
    ax.tick_params(which="both", labelsize=6)
    ax.grid(True, which="major", alpha=0.3)
    # The group's place names the panel in its legend: a panel title would run into the figure's.
    ax.legend(fontsize=5, title=group.split("@", 1)[-1], title_fontsize=6, loc="lower right")


@drawn_once()
def frame_time_chart(run, family, groups, folder):
    rows = math.ceil(len(groups) / PANEL_COLUMNS)
    columns = min(len(groups), PANEL_COLUMNS)
    width, height = 4.2 * max(columns, 2), 2.6 * rows + 0.8  # two columns wide at least: the title needs it
    fig, axes = plt.subplots(rows, columns, figsize=(width, height), squeeze=False)
    # Fixed margins in inches, not tight_layout: measuring every panel's tick labels took half the drawing time.
    fig.subplots_adjust(left=0.55 / width, right=1 - 0.1 / width, bottom=0.45 / height, top=1 - 0.6 / height,
                        wspace=0.25, hspace=0.3)
    for ax, (group, members) in zip(axes.flat, groups):
        draw_group(ax, group, members)
    for ax in list(axes.flat)[len(groups):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("ms per frame, per sample", fontsize=7)
    for ax in axes[:, 0]:
        ax.set_ylabel("fraction of samples at or below", fontsize=7)
    set_title(axes[0][0], run, f"{family}: distribution of sample times", [d for _, members in groups for d in members])
    marked = any(d.marks for _, members in groups for d in members)
    caption = (f"{family}: per group, each member's sample times sorted (logit scale, so the tail has room), "
               "every visit pooled; a sample is the mean of a batch of frames, so one long frame shows as its share of "
               "the batch")
    caption += ("; circle, square, triangle: litbench's p50, p90, p99 with their 95% intervals (shaded) where the "
                "samples allow one." if marked else "; no percentiles in these results, so none marked.")
    # In the report beside the forest plots: both are the members of each group, one by ratio, one by spread.
    return Chart("groups", save_figure(fig, folder / f"frame-times-{file_stem(family)}"), caption)


def frame_time_charts(run, folder):
    sampled = {g: cs for g, cs in groups_in_order(run).items() if any(c.samples_ns for c in cs)}
    if not sampled:
        print("skipped frame-time charts: no case has samples")
        return []
    families = sorted({cs[0].family for cs in sampled.values()})
    return [frame_time_chart(run, f, [(g, [distribution_of(c) for c in cs if c.samples_ns])
                                      for g, cs in sampled.items() if cs[0].family == f], folder)
            for f in families]
