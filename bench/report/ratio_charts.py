"""Per family: forest plots of every member's ratio to its group's baseline."""


from drawing import Chart, drawn_once, file_stem, forest, groups_in_order, plt, save_figure, set_title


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
