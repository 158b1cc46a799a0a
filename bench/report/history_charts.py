"""Per family: each member's ratio over the device's runs, with the steps and machine events litbench found."""

from dataclasses import dataclass

from drawing import Chart, drawn_once, file_stem, plt, save_figure


@dataclass
class FamilyTrend:
    family: str
    device: str
    cases: list  # context.history.trends.families[].cases, as results_reader checked them
    machine_events: list


def ratio_changes(case):
    return [c for c in case["changes"] if c["series"] == "ratio" and not c["machine_event"]]


@drawn_once()
def trend_chart(trend, folder):
    members = [c for c in trend.cases if not c["baseline"]]
    fig, ax = plt.subplots(figsize=(9, 3.2))
    for case in members:
        runs = [p["run"] for p in case["points"]]
        ratios = [p["ratio"] for p in case["points"]]
        below = [r - p["ratio_low"] for r, p in zip(ratios, case["points"])]
        above = [p["ratio_high"] - r for r, p in zip(ratios, case["points"])]
        line = ax.errorbar(runs, ratios, yerr=[below, above], marker="o", markersize=3, capsize=2, linewidth=1,
                           label=case["id"].split("@", 1)[0])
        for change in ratio_changes(case):
            ax.axvline(change["run"] - 0.5, color=line[0].get_color(), linestyle="--", linewidth=1)
    for event in trend.machine_events:
        ax.axvspan(event["run"] - 0.4, event["run"] + 0.4, color="#bbbbbb", alpha=0.5, linewidth=0)
    ax.locator_params(axis="x", integer=True)
    ax.set_xlabel("run in the history (grey: a machine event; dashed: a step found in that member's ratio)")
    ax.set_ylabel("time over the group's baseline")
    ax.legend(fontsize=6, loc="best")
    ax.set_title(f"{trend.family}: each member's ratio over runs, 95% CI of each run\n{trend.device}", fontsize=9, loc="left")
    fig.tight_layout()
    steps = sum(len(ratio_changes(c)) for c in members)
    return Chart("history", save_figure(fig, folder / f"history-{file_stem(trend.family)}"),
                 f"{trend.family}: the ratio of each member to its group's baseline over this device's runs with these settings; "
                 f"{steps} steps found, {len(trend.machine_events)} machine events.")


def history_charts(run, folder):
    history = run.history
    charts = []
    for family in history.get("families", []):
        if any(not c["baseline"] and len(c["points"]) > 1 for c in family["cases"]):
            trend = FamilyTrend(family["family"], run.device, family["cases"], history["machine_events"])
            charts.append(trend_chart(trend, folder))
    return charts
