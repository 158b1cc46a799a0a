"""Stress verdicts: every variant against every stress case it ran on."""


from drawing import Chart, drawn_once, matplotlib, plt, save_figure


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
