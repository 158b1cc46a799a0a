"""Precision against measuring time: how each case's interval narrowed as it was sampled."""

import math

from drawing import Chart, drawn_once, file_stem, log_axes, plt, save_figure, set_title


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
