"""Reading what litbench wrote: results.json and stress.json, checked key by key.

The one place the charts learn the results schema (bench/results/run_results.hpp
writes it): every chart reads through it, and a file of a newer schema_version
is refused.
"""

import json
import math
from dataclasses import dataclass, field
from pathlib import Path


# results_schema_version in bench/results/run_results.hpp; a file without one is version 1.
SCHEMA_VERSION = 3


class ResultsError(Exception):
    """Malformed or unreadable input: one message naming the file and the key."""


@dataclass
class Case:
    id: str
    variant: str
    family: str
    scene: str
    group: str
    baseline: str
    axes: dict
    width: int
    height: int
    median_ns: float
    ci_low_ns: float
    ci_high_ns: float
    noise: float
    noisy: bool
    stop_reason: str
    sample_count: int
    noise_history: list
    ratio: float
    ratio_low: float
    ratio_high: float
    pareto: bool
    samples_ns: list = field(default_factory=list)  # the "iteration" entries, in order
    anchor_ratio: float = None  # time relative to the anchor workload; None where the case had none
    visits: int = 1
    why: str = ""  # what differs from the baseline in counted fragments and instruction mix (litbench writes it)
    fragment_instructions: int = None  # of the fragment stage's static mix; None where it was not counted
    # Its error against the float64 reference; None where the run did not score (--no-reference).
    ref_max_abs: float = None
    ref_p99_abs: float = None
    # Its samples' percentiles with their 95% intervals (results/frame_times.hpp); None where litbench gave none.
    p50_ns: float = None
    p50_low_ns: float = None
    p50_high_ns: float = None
    p90_ns: float = None
    p90_low_ns: float = None
    p90_high_ns: float = None
    p99_ns: float = None
    p99_low_ns: float = None
    p99_high_ns: float = None

    @property
    def is_baseline(self):
        return self.id == self.baseline

    @property
    def axes_text(self):
        return ", ".join(f"{k}={v}" for k, v in sorted(self.axes.items())) or "-"


@dataclass
class Run:
    source: Path
    context: dict
    cases: list
    findings: list = field(default_factory=list)  # litbench's recommendation per family (empty in older results)
    light_sweeps: list = field(default_factory=list)  # the cost model's line per variant on each light-count series
    cost_model: list = field(default_factory=list)  # per variant and scene: the fit's terms, held-out error, cases
    history: dict = field(default_factory=dict)  # context.history, checked (read_history); {} without a history
    # litbench's analysis of the run (results/run_analysis.hpp): every sentence and formatted cell the
    # report shows of the findings, the A/A test, the warnings and the cost model; {} in older results.
    analysis: dict = field(default_factory=dict)

    @property
    def device(self):
        return self.context["gl_renderer"]

    @property
    def driver(self):
        return self.context["gl_version"]

    @property
    def settings(self):
        settings = self.context.get("settings")
        return settings if isinstance(settings, dict) else {}


# key -> (Case attribute, kind). Kinds say what JSON may hold: "number" also
# takes null, which litbench writes for infinity (a perfect PSNR, say).
CASE_KEYS = {
    "run_name": ("id", "string"),
    "variant": ("variant", "string"),
    "family": ("family", "string"),
    "scene": ("scene", "string"),
    "group": ("group", "string"),
    "baseline": ("baseline", "string"),
    "axes": ("axes", "object"),
    "width": ("width", "integer"),
    "height": ("height", "integer"),
    "real_time": ("median_ns", "number"),
    "ci_low": ("ci_low_ns", "number"),
    "ci_high": ("ci_high_ns", "number"),
    "noise": ("noise", "number"),
    "noisy": ("noisy", "boolean"),
    "stop_reason": ("stop_reason", "string"),
    "samples": ("sample_count", "integer"),
    "noise_history": ("noise_history", "array"),
    "ratio": ("ratio", "number"),
    "ratio_low": ("ratio_low", "number"),
    "ratio_high": ("ratio_high", "number"),
    "pareto": ("pareto", "boolean"),
}


# Written since litbench measured in visits with an anchor; older results lack them.
# Written by litbench since it reported frame-time tails; each bound only where its interval exists.
PERCENTILE_KEYS = [f"p{level}_{part}ns" for level in (50, 90, 99) for part in ("", "low_", "high_")]
PAIRED_KEYS = {"visits": ("visits", "integer")}


CONTEXT_KEYS = ("gl_renderer", "gl_version", "size")  # every chart title needs them


# What results.json's "findings" rows hold (recommend() in bench/results writes them).
FINDING_KEYS = {"family": "string", "where": "string", "groups": "array", "against": "string", "recommended": "string",
                "why": "string", "ratio": "number", "ratio_low": "number", "ratio_high": "number", "ratio_min": "number",
                "ratio_max": "number", "verdict": "string", "floor": "number", "scored": "boolean", "ref_p99_abs": "number",
                "ref_max_abs": "number", "stress": "string", "stress_case": "string", "passed_over": "string"}

# Written since the history: the shown ratio over earlier runs (across_runs 0: none).
FINDING_OPTIONAL_KEYS = {"across_runs": ("integer", 0), "across_ratio": ("number", 1.0), "across_low": ("number", 1.0),
                         "across_high": ("number", 1.0), "in_machine_state": ("boolean", False),
                         # since the pick among m members was corrected for: the interval's confidence and m
                         "confidence": ("number", 0.95), "chosen_among": ("integer", 1),
                         # since findings said what would settle an UNSURE row: the command to paste
                         "settle_command": ("string", ""), "settle_visits": ("integer", 0)}

# What context.history holds (history/run_history.hpp writes it): this run's machine state, and the trends per family.
MACHINE_STATE_KEYS = {"runs": "integer", "deviation": "number", "differs": "boolean", "line": "string"}
TREND_FAMILY_KEYS = {"family": "string", "cases": "array"}
TREND_CASE_KEYS = {"id": "string", "variant": "string", "baseline": "boolean", "points": "array", "changes": "array"}
TREND_POINT_KEYS = {"run": "integer", "ratio": "number", "ratio_low": "number", "ratio_high": "number", "anchor_ratio": "number",
                    "machine_event": "boolean"}
TREND_CHANGE_KEYS = {"series": "string", "run": "integer", "commit": "string", "size": "number", "confidence": "number",
                     "cause": "string", "machine_event": "boolean"}
MACHINE_EVENT_KEYS = {"run": "integer", "kind": "string", "deviation": "number"}

# What "light_sweeps" rows hold (results/light_sweeps.hpp writes them).
LIGHT_SWEEP_KEYS = {"family": "string", "scene": "string", "axes": "object", "fewest_lights": "number",
                    "most_lights": "number", "lines": "array", "crossovers": "array"}
SWEEP_LINE_KEYS = {"variant": "string", "fixed_ns": "number", "per_light_ns": "number", "per_light_low": "number",
                   "per_light_high": "number"}
SWEEP_CROSSOVER_KEYS = {"a": "string", "b": "string", "lights": "number", "time_ns": "number"}
# Written since a line carried its 95% interval and a crossover was kept only where the lines' intervals are
# apart at both ends: older lines read without a band.
SWEEP_LINE_OPTIONAL_KEYS = {"band": ("array", [])}
SWEEP_BAND_KEYS = {"lights": "number", "ns": "number", "low": "number", "high": "number"}
SWEEP_CROSSOVER_OPTIONAL_KEYS = {"lights_low": ("number", None), "lights_high": ("number", None)}
# What "cost_model" rows hold (results/cost_model.hpp writes them).
COST_FIT_KEYS = {"family": "string", "scene": "string", "variant": "string", "held_out_max_error": "number",
                 "terms": "array", "cases": "array"}
# Written since the cost model told one code from a code per light count and fitted times on the anchor;
# older fits read as one code, on measured times.
COST_FIT_OPTIONAL_KEYS = {"light_count_in_code": ("boolean", False), "basis": ("string", "time")}
COST_TERM_KEYS = {"unit": "string", "value": "number", "low": "number", "high": "number"}
COST_TERM_OPTIONAL_KEYS = {"determined": ("boolean", True)}  # absent before litbench said whether the interval holds 0
COST_CASE_KEYS = {"id": "string", "measured_ns": "number", "predicted_ns": "number", "held_out_ns": "number",
                  "residual": "number", "unexplained": "boolean"}


def is_kind(value, kind):
    # bool is an int in Python, so it is ruled out of the numeric kinds explicitly.
    if kind == "number":
        return value is None or (isinstance(value, (int, float)) and not isinstance(value, bool))
    if kind == "integer":
        return isinstance(value, int) and not isinstance(value, bool)
    return isinstance(value, {"string": str, "object": dict, "array": list, "boolean": bool}[kind])


def required(entry, key, kind, where):
    if key not in entry:
        raise ResultsError(f"{where}: missing key '{key}'")
    value = entry[key]
    if not is_kind(value, kind):
        raise ResultsError(f"{where}: key '{key}' should be a {kind}, not {json.dumps(value)[:40]}")
    return math.inf if value is None else value


def results_file(path):
    """A results folder or its results.json, as `litbench compare` takes them."""
    path = Path(path)
    return path / "results.json" if path.is_dir() else path


def read_json(file):
    try:
        with open(file, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise ResultsError(f"{file}: cannot read results ({e.strerror})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ResultsError(f"{file}: not JSON ({e})") from None


def case_from(entry, where):
    values = {attr: required(entry, key, kind, where) for key, (attr, kind) in CASE_KEYS.items()}
    # litbench writes infinity as null: an interval too few samples could give, or a perfect PSNR.
    values.update({attr: math.inf for key, (attr, kind) in CASE_KEYS.items() if kind == "number" and values[attr] is None})
    if "visits" in entry:
        values.update({attr: required(entry, key, kind, where) for key, (attr, kind) in PAIRED_KEYS.items()})
    if "why" in entry:
        values["why"] = required(entry, "why", "string", where)
    values.update({key: required(entry, key, "number", where) for key in PERCENTILE_KEYS if key in entry})
    # Absent where the run did not score; older files wrote zeros there, with a PSNR of 0.
    if "ref_max_abs" in entry and entry.get("ref_psnr_db") != 0:
        values.update({key: required(entry, key, "number", where) for key in ("ref_max_abs", "ref_p99_abs")})
    if "anchor_ratio" in entry:  # absent where the case had no anchor
        values["anchor_ratio"] = required(entry, "anchor_ratio", "number", where)
    if "instruction_mix" in entry:
        mix = required(entry, "instruction_mix", "object", where)
        stage = required(mix, "fragment", "object", f"{where}: instruction_mix")
        values["fragment_instructions"] = required(stage, "instructions", "integer", f"{where}: instruction_mix.fragment")
    for name, value in values["axes"].items():
        if not isinstance(value, str):
            raise ResultsError(f"{where}: key 'axes.{name}' should be a string")
    for i, point in enumerate(values["noise_history"]):
        if not (isinstance(point, list) and len(point) == 2 and all(is_kind(v, "number") for v in point)):
            raise ResultsError(f"{where}: key 'noise_history[{i}]' should be [measuring_s, noise]")
    return Case(**values)


def read_run(path):
    file = results_file(path)
    data = read_json(file)
    version = data.get("schema_version", 1) if isinstance(data, dict) else 1
    if not is_kind(version, "integer") or version > SCHEMA_VERSION:
        raise ResultsError(f"{file}: schema_version {json.dumps(version)} is newer than these charts read ({SCHEMA_VERSION}): "
                           "update litbench to read it")
    if not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
        raise ResultsError(f"{file}: missing key 'benchmarks' (not a litbench results file: no benchmarks[] array)")
    cases, samples = [], {}
    for i, entry in enumerate(data["benchmarks"]):
        where = f"{file}: benchmarks[{i}]"
        if not isinstance(entry, dict):
            raise ResultsError(f"{where}: should be an object")
        run_type = required(entry, "run_type", "string", where)
        if run_type == "iteration":
            name = required(entry, "run_name", "string", where)
            samples.setdefault(name, []).append(required(entry, "real_time", "number", where))
        elif run_type == "aggregate" and entry.get("aggregate_name") == "median":
            cases.append(case_from(entry, where))
    if not cases:
        raise ResultsError(f"{file}: benchmarks[] holds no median aggregate (key 'aggregate_name' = \"median\")")
    # The context after the cases: a broken case entry is the likelier and more telling fault.
    context = required(data, "context", "object", str(file))
    for key in CONTEXT_KEYS:
        required(context, key, "string", f"{file}: context")
    for c in cases:
        c.samples_ns = samples.get(c.id, [])
    findings = checked_rows(data.get("findings", []), FINDING_KEYS, f"{file}: findings", FINDING_OPTIONAL_KEYS)
    light_sweeps = read_light_sweeps(data, file)
    cost_model = nested_rows(data, "cost_model", COST_FIT_KEYS, {"terms": COST_TERM_KEYS, "cases": COST_CASE_KEYS}, file,
                             COST_FIT_OPTIONAL_KEYS, {"terms": COST_TERM_OPTIONAL_KEYS})
    analysis = read_analysis(data, len(findings), file)
    return Run(file, context, cases, findings, light_sweeps, cost_model, read_history(context, file), analysis)


# What "analysis" holds (results/run_analysis.cpp writes it).
ANALYSIS_KEYS = {"findings": "array", "findings_legend": "string", "self_test": "object", "self_test_line": "string",
                 "machine_state_line": "string", "machine_state_differs": "boolean", "warnings": "array", "clock_line": "string",
                 "cost_model_title": "string", "cost_model_legend": "string", "cost_rows": "array", "cost_model_notes": "array"}
FINDING_CELL_KEYS = {k: "string" for k in ("ratio", "ci_note", "verdict", "across_note", "groups_note", "same", "differing", "near_floor",
                                           "settle", "ref_p99", "ref_max", "stress")}
COST_ROW_KEYS = {k: "string" for k in ("variant", "scene", "terms", "held_out", "unexplained")}


def read_analysis(data, finding_count, file):
    """results.json's "analysis", checked: one cell row per finding; {} where absent (older results, a snapshot)."""
    if "analysis" not in data:
        return {}
    where = f"{file}: analysis"
    raw = required(data, "analysis", "object", str(file))
    analysis = {key: required(raw, key, kind, where) for key, kind in ANALYSIS_KEYS.items()}
    analysis["findings"] = checked_rows(analysis["findings"], FINDING_CELL_KEYS, f"{where}.findings")
    if len(analysis["findings"]) != finding_count:
        raise ResultsError(f"{where}.findings: {len(analysis['findings'])} rows for {finding_count} findings")
    analysis["cost_rows"] = checked_rows(analysis["cost_rows"], COST_ROW_KEYS, f"{where}.cost_rows")
    for key in ("warnings", "cost_model_notes"):
        if not all(isinstance(line, str) for line in analysis[key]):
            raise ResultsError(f"{where}.{key}: should hold strings")
    return analysis


def read_light_sweeps(data, file):
    """results.json's light_sweeps, each line's band checked. An older file's crossovers, which lack the interval,
    are dropped: they were wherever two fitted lines crossed, unchecked against the lines' intervals."""
    sweeps = nested_rows(data, "light_sweeps", LIGHT_SWEEP_KEYS, {"lines": SWEEP_LINE_KEYS, "crossovers": SWEEP_CROSSOVER_KEYS}, file,
                         child_optional_keys={"lines": SWEEP_LINE_OPTIONAL_KEYS, "crossovers": SWEEP_CROSSOVER_OPTIONAL_KEYS})
    for i, sweep in enumerate(sweeps):
        for j, line in enumerate(sweep["lines"]):
            line["band"] = checked_rows(line["band"], SWEEP_BAND_KEYS, f"{file}: light_sweeps[{i}].lines[{j}].band")
        sweep["crossovers"] = [x for x in sweep["crossovers"] if x["lights_low"] is not None]
    return sweeps


def read_history(context, file):
    """context.history checked: {"machine_state": {...}, "families": [...], "machine_events": [...]}; {} where absent."""
    if "history" not in context:
        return {}
    where = f"{file}: context.history"
    history = required(context, "history", "object", str(file))
    state = required(history, "machine_state", "object", where)
    out = {"machine_state": {key: required(state, key, kind, f"{where}.machine_state") for key, kind in MACHINE_STATE_KEYS.items()},
           "families": [], "machine_events": []}
    if "trends" not in history:  # the run could not be stored
        return out
    trends = required(history, "trends", "object", where)
    out["machine_events"] = checked_rows(required(trends, "machine_events", "array", f"{where}.trends"), MACHINE_EVENT_KEYS,
                                         f"{where}.trends.machine_events")
    families = checked_rows(required(trends, "families", "array", f"{where}.trends"), TREND_FAMILY_KEYS, f"{where}.trends.families")
    for i, family in enumerate(families):
        family["cases"] = checked_rows(family["cases"], TREND_CASE_KEYS, f"{where}.trends.families[{i}].cases")
        for j, case in enumerate(family["cases"]):
            at = f"{where}.trends.families[{i}].cases[{j}]"
            case["points"] = checked_rows(case["points"], TREND_POINT_KEYS, f"{at}.points")
            case["changes"] = checked_rows(case["changes"], TREND_CHANGE_KEYS, f"{at}.changes")
    out["families"] = families
    return out


def checked_rows(rows, keys, where, optional_keys=None):
    """Each row's `keys`, checked, and its `optional_keys` (key -> (kind, value where absent))."""
    if not isinstance(rows, list):
        raise ResultsError(f"{where}: should be an array")
    checked = []
    for i, r in enumerate(rows):
        r = r if isinstance(r, dict) else {}
        row = {key: required(r, key, kind, f"{where}[{i}]") for key, kind in keys.items()}
        for key, (kind, absent) in (optional_keys or {}).items():
            row[key] = required(r, key, kind, f"{where}[{i}]") if key in r else absent
        checked.append(row)
    return checked


def nested_rows(data, key, keys, children, file, optional_keys=None, child_optional_keys=None):
    """results.json's array `key` of rows holding arrays of rows (`children`: key -> their keys,
    `child_optional_keys`: key -> their optional keys); [] where absent, as in results older than it."""
    rows = checked_rows(data.get(key, []), keys, f"{file}: {key}", optional_keys)
    for i, row in enumerate(rows):
        for child, child_keys in children.items():
            row[child] = checked_rows(row[child], child_keys, f"{file}: {key}[{i}].{child}", (child_optional_keys or {}).get(child))
    return rows


@dataclass
class StressRun:
    cases: list
    scores: list
    variants: list


def read_stress(folder):
    """`litbench stress` results kept beside the run (the main job writes both), or None."""
    file = folder / "stress.json"
    if not file.is_file():
        return None
    stress = read_json(file)
    where = str(file)
    return StressRun(required(stress, "cases", "array", where), required(stress, "scores", "array", where),
                     required(stress, "variants", "array", where))
