"""Run time against the error from the float64 reference, with each family's Pareto front."""

import math

from drawing import Chart, drawn_once, log_axes, ms, plt, save_figure, set_title


ERROR_FLOOR = 1e-9  # a zero error has no place on a log axis; it is drawn here and labelled so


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
    scored = [c for c in run.cases if c.ref_max_abs is not None and math.isfinite(c.ref_max_abs)]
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
