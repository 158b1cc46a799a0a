"""report.html: the findings first, then the groups, the charts, the images and the context."""

import glob
import html
import math
from pathlib import Path
from urllib.parse import quote

from drawing import file_stem, groups_in_order, ms, natural_key, sizes_text


DETAIL_SECTIONS = [  # report section -> heading; also the order of the charts
    ("groups", "Time per variant, per group"),
    ("lights", "Light-count sweeps"),
    ("resolution", "Resolution sweeps"),
    ("tessellation", "Tessellation sweeps"),
    ("error", "Run time against error"),
    ("instructions", "Time against static instruction count"),
    ("history", "History: ratios over this device's runs"),
]


APPENDIX_SECTIONS = [("precision", "Precision against measuring time")]


STYLE = """
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1400px; }
table { border-collapse: collapse; font-size: 0.85em; margin-bottom: 1em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
tr.noisy td { background: #fff3e0; }
figure { display: inline-block; margin: 0.5em; vertical-align: top; }
figure.chart { width: 640px; max-width: 100%; }
figure.chart img { width: 100%; border: 1px solid #eee; }
figure.frame { margin: 0.2em; }
figure.frame img { width: 192px; image-rendering: pixelated; border: 1px solid #ddd; }
.case { margin: 0 1.5em 1em 0; }
.case p { font-size: 0.85em; margin: 0; font-weight: bold; }
figcaption { font-size: 0.8em; max-width: 60em; }
h1 { font-size: 1.3em; margin: 0 0 0.3em; }
h2 { margin: 0.6em 0 0.4em; }
#findings { font-size: 0.8em; line-height: 1.2; }
#findings td, #findings th { padding: 0.1em 0.4em; }
#findings td { white-space: nowrap; }
#findings td.where { white-space: normal; min-width: 9em; max-width: 15em; }
#findings details { display: inline-block; vertical-align: top; }
#findings details[open] { white-space: normal; max-width: 30em; }
#findings summary { cursor: pointer; }
p.legend, p.self-test, p.warning { font-size: 0.85em; margin: 0.3em 0; }
p.warning { color: #8a4b00; }
.grid { display: flex; flex-wrap: wrap; }
"""


# The one script: it lets a headless browser (tests/report_test.cpp) say whether every
# image really loaded and where the findings table sits. The report reads the same without it.
IMAGE_CHECK = """
window.addEventListener("load", function () {
  var findings = document.getElementById("findings");
  if (findings) {
    var box = findings.getBoundingClientRect();
    document.getElementById("layout-check").textContent = "findings table from " + Math.round(box.top + window.scrollY) +
      " to " + Math.round(box.bottom + window.scrollY) + " px, right edge at " + Math.round(box.right) + " px, of a " +
      window.innerWidth + "x" + window.innerHeight +
      " window; " + findings.querySelectorAll("th.family").length + " families";
  }
  var images = Array.prototype.slice.call(document.images);
  var broken = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); });
  var loaded = images.length - broken.length;
  document.body.dataset.imagesLoaded = loaded + "/" + images.length;
  document.getElementById("image-check").textContent = broken.length === 0
    ? "all " + loaded + " images loaded"
    : loaded + " of " + images.length + " images loaded; broken: " +
      broken.map(function (i) { return i.getAttribute("src"); }).join(", ");
});
"""


def e(value):
    return html.escape(str(value))


def href(folder, path):
    return quote(Path(path).relative_to(folder).as_posix())


# What a reader checks first leads; any other key the run wrote follows, so new ones show up unasked.
CONTEXT_FIRST = ("gl_renderer", "gl_version", "egl_device", "size", "date", "timer", "settings", "accounting")


def device_and_settings(context):
    ordered = {k: context[k] for k in CONTEXT_FIRST if k in context}
    ordered.update({k: v for k, v in context.items() if k not in ordered})
    return context_table(ordered)


def context_table(value):
    """Nested objects as nested tables, lists one item a line, numbers formatted, nothing printed as None."""
    if isinstance(value, dict):
        rows = "".join(f"<tr><th>{e(k)}</th><td>{context_table(v)}</td></tr>" for k, v in value.items())
        return f"<table>{rows}</table>" if rows else "none"
    if value and isinstance(value, list) and all(isinstance(v, dict) for v in value):
        return records_table(value)
    if value and isinstance(value, list) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        return ", ".join(num(v) for v in value)
    if isinstance(value, list):
        return "<br>".join(context_table(v) for v in sorted(value, key=lambda v: natural_key(str(v)))) if value else "none"
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        return num(value)
    return e(value)


def records_table(records):
    """A list of objects (merged_from, skipped) as one table, a row each."""
    keys = list(dict.fromkeys(k for r in records for k in r))
    head = "".join(f"<th>{e(k)}</th>" for k in keys)
    rows = "".join("<tr>" + "".join(f"<td>{context_table(r.get(k, ''))}</td>" for k in keys) + "</tr>" for r in records)
    return f"<table><tr>{head}</tr>{rows}</table>"


def num(value):
    """Every number the report prints: three significant figures, powers of ten outside [0.001, 10^6), ∞ for infinity."""
    if isinstance(value, bool) or not isinstance(value, (int, float, type(None))):
        return e(value)
    if value is None or math.isinf(value):
        return "∞"  # litbench writes infinity as null
    if isinstance(value, int) or value == 0:
        return str(value)
    if math.isnan(value):
        return "–"
    if not 1e-3 <= abs(value) < 1e6:
        mantissa, exponent = f"{value:.2e}".split("e")
        return f"{mantissa}×10<sup>{int(exponent)}</sup>"
    digits = max(0, 2 - math.floor(math.log10(abs(value))))
    return f"{float(f'{value:.3g}'):.{digits}f}"


def interval(value, low, high):
    return f"{num(value)} [{num(low)}, {num(high)}]"


def percent(c):
    return 100 * c.noise  # the relative half-width of the median's CI, as litbench computed it


FINDINGS_HEAD = ["family", "where", "recommended", "ratio [CI] vs", "verdict", "ref p99 / max", "stress", "why"]


def on_demand(shown, details):
    """One line in the table; the rest a click away."""
    return f"<details><summary>{shown}</summary>{details}</details>" if details else shown


def short(text, length=28):
    return text if len(text) <= length else text[:length - 1].rstrip() + "…"


def verdict_cell(f, cells):
    """The verdict on one line (SAME's claim, a near-floor mark, UNSURE's visits to settle it); the why behind it on demand."""
    same_claim, _, same_rest = cells["same"].partition(": ")
    shown = f"<strong>{e(same_claim or cells['verdict'] or '–')}</strong>"
    if cells["near_floor"]:
        shown += " <small>(near the floor)</small>"
    if cells["settle"]:
        shown += f" <small>to settle: {f['settle_visits']} visits</small>" if f["settle_visits"] else " <small>not by visits</small>"
    details = [e(t) for t in (same_rest, cells["differing"], cells["near_floor"], cells["settle"]) if t]
    if f["settle_command"]:
        details.append(f"<code>{e(f['settle_command'])}</code>")
    return on_demand(shown, "<br>".join(f"<small>{d}</small>" for d in details))


def member(family, variant):
    """A variant id without its family's prefix, which the row's family cell already says."""
    return variant[len(family) + 1:] if variant.startswith(family + "/") else variant


def finding_cells(f, cells):
    """One finding as (html, is_number) cells, in FINDINGS_HEAD's order, one line each: its text as litbench wrote it
    (`cells`, results.json's analysis.findings), the same words `litbench run` prints; notes and long text on demand."""
    why = "<br>".join(e(t) for t in (f["why"], f["passed_over"]) if t)
    why_cell = on_demand(e(short(f["why"] or f["passed_over"])), why) if why else "–"
    if not f["recommended"]:
        return [(e(f["where"]), False), ("none", False)] + [("–", False)] * 5 + [(why_cell, False)]
    notes = "<br>".join(f"<small>{e(cells[k])}</small>" for k in ("ci_note", "across_note", "groups_note") if cells[k])
    shown = f"{e(cells['ratio'])} <small>vs {e(member(f['family'], f['against']))}</small>" if cells["ratio"] else "1 (baseline)"
    ratio = on_demand(shown, notes)
    errors = f"{e(cells['ref_p99'])} / {e(cells['ref_max'])}" if cells["ref_p99"] else "not scored"
    stress_verdict, _, _ = cells["stress"].partition(" (")
    stress = on_demand(e(stress_verdict), e(cells["stress"])) if cells["stress"] != stress_verdict else e(cells["stress"] or "not run")
    return [(e(f["where"]), False), (f"<strong>{e(member(f['family'], f['recommended']))}</strong>", False), (ratio, True),
            (verdict_cell(f, cells), False), (errors, True), (stress, False), (why_cell, False)]


def findings_table(run):
    if not run.findings or not run.analysis:
        return ("<p>No findings in this results file (written before litbench computed them): "
                "<code>litbench chart DIR</code> computes them.</p>")
    rows = []
    by_family = {}
    for f, cells in zip(run.findings, run.analysis["findings"]):
        by_family.setdefault(f["family"], []).append((f, cells))
    for family, findings in by_family.items():
        # One row per family: a family whose answer changes along an axis spans several lines of that row.
        span = f' rowspan="{len(findings)}"' if len(findings) > 1 else ""
        for i, (f, cells) in enumerate(findings):
            kinds = ["where"] + [""] * (len(FINDINGS_HEAD) - 1)  # the place may wrap; every other cell is one line
            row = "".join(f'<td class="{"num" if n else k}">{t}</td>' for (t, n), k in zip(finding_cells(f, cells), kinds))
            head = f'<th class="family"{span}>{e(family)}</th>' if i == 0 else ""
            rows.append(f"<tr>{head}{row}</tr>")
    head = "".join(f"<th>{e(h)}</th>" for h in FINDINGS_HEAD)
    return (f'<table id="findings"><thead><tr>{head}</tr></thead><tbody>{"".join(rows)}</tbody></table>'
            f"<p class=\"legend\"><small>{e(run.analysis['findings_legend'])}</small></p>")


GROUP_HEAD = ["variant", "ms/frame", "±CI %", "p50 / p90 / p99 ms", "ratio [95% CI]", "vs anchor", "samples", "visits", "stop", "ref p99", "ref max", "front",
              "why"]


def scored(error):
    return "not scored" if error is None else num(error)


def group_row(c):
    """One case as (html, is_number) cells, in GROUP_HEAD's order."""
    baseline = " <small>(baseline)</small>" if c.is_baseline else ""
    tail = " / ".join(num(ms(v)) for v in (c.p50_ns, c.p90_ns, c.p99_ns)) if c.p50_ns is not None else "–"
    return [(e(c.variant) + baseline, False), (num(ms(c.median_ns)), True), (num(percent(c)), True), (tail, True),
            (interval(c.ratio, c.ratio_low, c.ratio_high), True), (num(c.anchor_ratio) if c.anchor_ratio is not None else "–", True),
            (str(c.sample_count), True), (str(c.visits), True), (e(c.stop_reason), False), (scored(c.ref_p99_abs), True),
            (scored(c.ref_max_abs), True), ("★" if c.pareto else "", False), (f"<small>{e(c.why)}</small>", False)]


COST_HEAD = ["variant", "scene", "terms (95% CI)", "held-out max error", "unexplained cases"]
COST_CELLS = ["variant", "scene", "terms", "held_out", "unexplained"]


def cost_model_table(run):
    """litbench's cost model per variant and scene, as its analysis words it."""
    rows = run.analysis.get("cost_rows", [])
    if not rows:
        return ("<p>No cost model in this run: it needs counted fragments (pipeline statistics) on cases whose fragments "
                "or lights vary.</p>")
    head = "".join(f"<th>{e(h)}</th>" for h in COST_HEAD)
    body = "".join("<tr>" + "".join(f"<td>{e(r[k])}</td>" for k in COST_CELLS) + "</tr>" for r in rows)
    notes = "".join(f"<p>{e(n)}</p>" for n in run.analysis["cost_model_notes"])
    return (f"<p>{e(run.analysis['cost_model_title'])}. {e(run.analysis['cost_model_legend'])}</p>"
            f"<table><tr>{head}</tr>{body}</table>{notes}")


def group_tables(run):
    """Per group, its members fastest first."""
    head = "".join(f"<th>{e(h)}</th>" for h in GROUP_HEAD)
    parts = []
    for group, cases in groups_in_order(run).items():
        rows = []
        for c in sorted(cases, key=lambda c: c.ratio):
            cells = "".join(f'<td class="num">{text}</td>' if number else f"<td>{text}</td>" for text, number in group_row(c))
            # A CI wider than the run asked for: the row says so before its numbers are trusted.
            rows.append(f'<tr class="noisy">{cells}</tr>' if c.noisy else f"<tr>{cells}</tr>")
        parts.append(f"<h3>{e(group)}</h3><table><tr>{head}</tr>{''.join(rows)}</table>")
    return ("".join(parts) + "<p><small>p50 / p90 / p99: percentiles of the case's sample times (each sample a batch of "
            "frames), pooled over its visits. Sorted by ratio to the group's baseline. Shaded: noisier than the run's precision "
            "target (noisy). ★: on its group's Pareto front (no member both faster and more accurate). why: against the "
            "baseline, the fragment shader invocations counted and the fragment stage's static instruction mix (optimised "
            "SPIR-V).</small></p>")


def chart_figure(folder, c):
    svg = href(folder, c.png.with_suffix(".svg"))
    return (f'<figure class="chart"><a href="{svg}"><img src="{href(folder, c.png)}" alt="{e(c.caption)}"></a>'
            f'<figcaption>{e(c.caption)} (<a href="{svg}">SVG</a>)</figcaption></figure>')


def chart_sections(folder, charts, sections):
    parts = []
    for kind, heading in sections:
        figures = [chart_figure(folder, c) for c in charts if c.kind == kind]
        if figures:
            parts.append(f"<h2>{e(heading)}</h2>" + "".join(figures))
    return "".join(parts)


# compare/evidence.hpp names a heatmap <stem>--vs--<other>.heat-<worst>.png.
REFERENCE_HEATMAP = "--vs--reference.heat-"


def heat_worst(heatmap, stem):
    return heatmap.name[len(stem) + len(REFERENCE_HEATMAP):-len(".png")]


def case_images(folder, case):
    """The case's frame beside its heatmaps against the reference (litbench run --images), or "" if none was written."""
    stem = file_stem(case.id)
    images = folder / "images"
    frame = images / f"{stem}.png"
    heatmaps = sorted(Path(p) for p in glob.glob(str(images / f"{glob.escape(stem)}{REFERENCE_HEATMAP}*.png")))
    figures = []
    if frame.is_file():
        figures.append(f'<figure class="frame"><img src="{href(folder, frame)}" alt="{e(case.id)}"><figcaption>image</figcaption></figure>')
    for h in heatmaps:
        figures.append(f'<figure class="frame"><img src="{href(folder, h)}" alt="{e(case.id)} heatmap">'
                       f"<figcaption>|image − reference|, worst {num(float(heat_worst(h, stem)))} (boxed)</figcaption></figure>")
    if not figures:
        return ""
    return f'<div class="case"><div>{"".join(figures)}</div><p>{e(case.id)}</p></div>'


def image_sections(folder, run):
    parts = []
    for family in sorted({c.family for c in run.cases}):
        blocks = "".join(case_images(folder, c) for c in run.cases if c.family == family)
        if blocks:
            parts.append(f'<h3>{e(family)}</h3><div class="grid">{blocks}</div>')
    if not parts:
        return "<p>No images: run with <code>--images</code> to see each variant next to its heatmap.</p>"
    return "".join(parts)


def stress_section(folder, stress, charts):
    if stress is None:
        return ""
    scores = stress.scores
    summary = records_table([{k: v.get(k, "") for k in ("variant", "worst", "worst_case", "robust", "fragile", "broken", "skipped")}
                             for v in stress.variants])
    keys = ("case", "variant", "verdict", "nan", "inf", "max_error", "p99_error", "jitter_changed_pixels", "jitter_off_edge_pixels", "reason")
    failing = [{k: s.get(k, "") for k in keys} for s in scores if s.get("verdict") not in ("robust", "skipped")]
    figures = "".join(chart_figure(folder, c) for c in charts if c.kind == "stress")
    return (f"<h2>Numerical stress</h2><p>{len(stress.cases)} stress cases, {len(scores)} variant × case scores "
            f"(<code>litbench stress</code>).</p>{figures}<p>Per variant, its worst verdict and the case that gave it:</p>{summary}"
            f"<h3>What is not robust</h3>{records_table(failing) if failing else '<p>Nothing: every variant was robust.</p>'}")


def self_test_paragraph(run):
    """The run's own honesty, measured (run --aa), then what a reader must know before trusting the numbers."""
    a = run.analysis
    if not a:
        return ""
    strong = a["self_test"]["pairs"] > 0
    line = f"<strong>{e(a['self_test_line'])}</strong>" if strong else e(a["self_test_line"])
    warnings = "".join(f'<p class="warning">Warning: {e(w)}</p>' for w in a["warnings"])
    clock = f'<p class="legend">{e(a["clock_line"])}</p>' if a["clock_line"] else ""
    return f'<p class="self-test">{line}</p>{warnings}{clock}'


def machine_state_paragraph(run):
    """This run's anchor against the device's history, and the steps and machine events found there."""
    history = run.history
    if not history:
        return "<p class=\"machine\">No history: run without <code>--history ''</code> to keep one.</p>"
    line = run.analysis.get("machine_state_line", "")
    if not line:
        text = "Fewer than 3 earlier runs of this anchor on this device: its machine state cannot be judged yet."
    elif run.analysis["machine_state_differs"]:
        text = f"<strong>Warning: {e(line)}</strong>."
    else:
        text = e(line) + "."
    steps = [f"{e(c['id'])}: {e(ch['series'])} {100 * ch['size']:+.1f}% from run {ch['run']} (commit {e(ch['commit'])}, "
             f"confidence {ch['confidence']:.3f}; {e(ch['cause'])})"
             for family in history["families"] for c in family["cases"] for ch in c["changes"] if not ch["machine_event"]]
    moved = sum(ch["machine_event"] for family in history["families"] for c in family["cases"] for ch in c["changes"])
    events = [f"run {ev['run']} ({e(ev['kind'])}, anchor {100 * ev['deviation']:+.1f}%)" for ev in history["machine_events"]]
    listed = "".join(f"<li>{s}</li>" for s in steps) or "<li>no steps in these cases' series</li>"
    return (f'<p class="machine">{text}</p><p>Steps found in this device\'s history:</p><ul>{listed}</ul>'
            f"<p>Machine events (the anchor's own steps and outlying runs): {', '.join(events) or 'none'}; "
            f"{moved} series stepped at one with no source change, which are not counted as changes.</p>")


def report_html(folder, run, charts, stress):
    title = f"litbench: {run.device} · {sizes_text(run, run.cases)}"
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{e(title)}</title>
<style>{STYLE}</style><script>{IMAGE_CHECK}</script></head>
<body>
<h1>{e(title)}</h1>
<h2>Findings</h2>
{findings_table(run)}
{self_test_paragraph(run)}
{machine_state_paragraph(run)}
<h2>Per group, fastest first</h2>
{group_tables(run)}
<h2>Why: the cost model</h2>
{cost_model_table(run)}
{chart_sections(folder, charts, DETAIL_SECTIONS)}
{stress_section(folder, stress, charts)}
<h2>Images and heatmaps against the float64 reference</h2>
<p>Every heatmap is drawn on one logarithmic scale, shown by the bar beside it, so colours compare across cases; the worst pixel is boxed in cyan.</p>
{image_sections(folder, run)}
<h2>Appendix</h2>
{chart_sections(folder, charts, APPENDIX_SECTIONS)}
<h2>Device and settings</h2>
{device_and_settings(run.context)}
<p id="image-check">image check not run (it needs JavaScript; the report does not)</p>
<p id="layout-check"></p>
</body></html>
"""
