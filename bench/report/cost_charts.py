"""Per family: measured time against the fragment stage's static instruction count."""

from drawing import Chart, ci_whiskers, drawn_once, file_stem, frame_time_axes, log_axes, ms, plt, save_figure, set_title


@drawn_once()
def instruction_chart(run, family, cases, folder):
    fig, ax = plt.subplots(figsize=(9, 5))
    variants = sorted({c.variant for c in cases})
    for i, variant in enumerate(variants):
        cs = [c for c in cases if c.variant == variant]
        ax.errorbar([c.fragment_instructions for c in cs], [ms(c.median_ns) for c in cs], yerr=ci_whiskers(cs),
                    fmt="o", markersize=4, capsize=2, color=f"C{i % 10}", label=variant)
        for c in cs:  # which case each point is: the same code on several scenes or light counts
            where = c.scene + "".join(f" {k}={v}" for k, v in sorted(c.axes.items()))
            ax.annotate(where, (c.fragment_instructions, ms(c.median_ns)), textcoords="offset points", xytext=(3, 2), fontsize=5.5)
    log_axes(ax, x=False)
    frame_time_axes(ax, "fragment-stage instructions (optimised SPIR-V, static)")
    set_title(ax, run, f"{family}: time against static instruction count", cases)
    fig.tight_layout()
    return Chart("instructions", save_figure(fig, folder / f"instructions-{file_stem(family)}"),
                 f"{family}: each case's median time against its fragment stage's instruction count in the optimised "
                 "SPIR-V; more instructions need not mean more time (a loop runs per light, a branch may be skipped).")


def instruction_charts(run, folder):
    counted = [c for c in run.cases if c.fragment_instructions is not None]
    if not counted:
        print("skipped the instruction-count charts: no case has a static instruction mix")
    families = sorted({c.family for c in counted})
    return [instruction_chart(run, f, [c for c in counted if c.family == f], folder) for f in families]
