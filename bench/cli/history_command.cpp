// `litbench history import|list|show|changes`: the runs the history holds, a
// case's series, and the steps found in them (history/case_series.hpp).
#include <algorithm>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "core/filter_pattern.hpp"
#include "history/case_series.hpp"

namespace litbench::cli {
namespace {

struct HistoryOptions {
    std::string file = default_history_file;
    std::vector<std::string> folders;
    std::string case_id, filter;
    bool json = false;
};

int import_folders(const HistoryOptions& o) {
    if (o.file.empty()) throw InputError("history import: --history is empty: nowhere to import into");
    HistoryStore store(o.file);
    std::size_t added = 0;
    for (const std::string& folder : o.folders) {
        const bool stored = store.append(read_results(folder), folder);
        added += stored;
        fmt::print("{}: {}\n", folder, stored ? "added" : "already in the history");
    }
    fmt::print("{} of {} runs added to {}\n", added, o.folders.size(), o.file);
    return 0;
}

int list_runs(const HistoryOptions& o) {
    const std::vector<StoredRun> runs = existing_history(o.file).runs();
    if (o.json) {
        nlohmann::json out = nlohmann::json::array();
        for (const StoredRun& r : runs)
            out.push_back({{"run", r.id}, {"date", r.date}, {"commit", r.commit}, {"device", r.device_key}, {"renderer", r.renderer},
                           {"anchor_ns", r.anchor_ns}, {"cases", r.cases}, {"source", r.source}});
        fmt::print("{}\n", out.dump(1));
        return 0;
    }
    Table table({"run", "date", "commit", "device", "anchor ms", "cases", "source"});
    for (const StoredRun& r : runs)
        table.add({std::to_string(r.id), r.date, r.commit, r.renderer, fmt::format("{:.3f}", r.anchor_ns * 1e-6), std::to_string(r.cases), r.source});
    table.print();
    return 0;
}

int show_case(const HistoryOptions& o) {
    const HistoryStore store = existing_history(o.file);
    const std::vector<CaseSeries> all = case_series(store.points({.case_id = o.case_id}));
    if (all.empty()) throw InputError(fmt::format("{}: no case '{}' in the history (`litbench history list` shows its runs)", o.file, o.case_id));
    nlohmann::json out = nlohmann::json::array();
    for (const CaseSeries& s : all) {
        const std::set<std::int64_t> events = event_runs(machine_events(store.runs(s.device_key)));
        nlohmann::json points = nlohmann::json::array();
        Table table({"run", "date", "commit", "ratio", "95% CI", "vs anchor", "anchor ms", "machine"});
        for (const CasePoint& p : s.points) {
            points.push_back(to_json(p, events.contains(p.run)));
            table.add({std::to_string(p.run), p.date, p.commit, fmt::format("{:.3f}", p.ratio), fmt::format("[{:.3f}, {:.3f}]", p.ratio_low, p.ratio_high),
                       fmt::format("{:.3f}", p.anchor_ratio), fmt::format("{:.3f}", p.run_anchor_ns * 1e-6), events.contains(p.run) ? "event" : ""});
        }
        out.push_back({{"case", s.case_id}, {"device", s.device_key}, {"settings", s.settings_key}, {"points", points}});
        if (o.json) continue;
        fmt::print("{} on device {}, settings {}:\n", s.case_id, s.device_key, s.settings_key);
        table.print();
    }
    if (o.json) fmt::print("{}\n", out.dump(1));
    return 0;
}

void print_machine_event(const MachineEvent& e) {
    fmt::print("machine event at run {} ({}, {}): the anchor {} {:+.1f}%{}\n", e.run, e.date, e.commit,
               e.kind == MachineEventKind::step ? "stepped" : "ran", 100 * e.deviation,
               e.kind == MachineEventKind::step ? fmt::format(" (confidence {:.3f})", e.confidence) : " against its earlier runs");
}

void print_change(const CaseSeries& s, const CaseChange& c) {
    fmt::print("{}: {} stepped {:+.1f}% at run {} ({}, commit {}), confidence {:.3f}; {}\n", s.case_id, to_string(c.kind), 100 * c.size,
               c.run, c.date, c.commit, c.confidence, to_string(c.cause));
}

// Per device: its machine events, then each case's steps; those that start at
// a machine event with no source change are counted there, not listed as changes.
int list_changes(const HistoryOptions& o) {
    const HistoryStore store = existing_history(o.file);
    const std::optional<std::regex> filter = o.filter.empty() ? std::nullopt : std::optional(filter_pattern("--filter", o.filter));
    nlohmann::json changes = nlohmann::json::array(), events = nlohmann::json::object();
    std::map<std::string, std::set<std::int64_t>> event_runs_of;
    std::map<std::int64_t, std::size_t> moved_with_machine;
    std::size_t found = 0;
    for (const CaseSeries& s : case_series(store.points({}))) {
        if (!events.contains(s.device_key)) {
            const std::vector<MachineEvent> machine = machine_events(store.runs(s.device_key));
            events[s.device_key] = nlohmann::json::array();
            for (const MachineEvent& e : machine) events[s.device_key].push_back(to_json(e));
            if (!o.json) std::ranges::for_each(machine, print_machine_event);
            event_runs_of[s.device_key] = event_runs(machine);
        }
        if (filter && !std::regex_search(s.case_id, *filter)) continue;
        for (const CaseChange& c : case_changes(s, event_runs_of[s.device_key])) {
            nlohmann::json j = to_json(c);
            j["case"] = s.case_id, j["device"] = s.device_key;
            changes.push_back(j);
            if (c.machine_event) {
                ++moved_with_machine[c.run];
                continue;
            }
            ++found;
            if (!o.json) print_change(s, c);
        }
    }
    if (o.json) return fmt::print("{}\n", nlohmann::json{{"machine_events", events}, {"changes", changes}}.dump(1)), 0;
    for (const auto& [run, count] : moved_with_machine)
        fmt::print("{} series stepped at run {} where the machine moved (an event, or the anchor's own level), with no source change: "
                   "not counted as changes\n", count, run);
    fmt::print("{} steps in the cases' series\n", found);
    return 0;
}

}  // namespace

Command add_history(CLI::App& app, const CommonOptions&) {
    auto* sub = app.add_subcommand("history", "the runs each device's history holds: import results, list runs, show a case, find steps");
    sub->require_subcommand(1);
    auto o = std::make_shared<HistoryOptions>();
    auto* import = sub->add_subcommand("import", "add existing results folders to the history (each run once)");
    import->add_option("FOLDERS", o->folders, "results folders or results.json files")->required()->expected(1, -1);
    auto* list = sub->add_subcommand("list", "every stored run: date, commit, device, anchor time, cases");
    auto* show = sub->add_subcommand("show", "one case over the runs: ratio with its interval, anchor-normalised time, machine events");
    show->add_option("CASE", o->case_id, "case id (variant@scene/axis=value...)")->required();
    auto* changes = sub->add_subcommand("changes", "steps in each case's series (run, commit, size, confidence) and the machine's events");
    changes->add_option("--filter", o->filter, "regex on case ids");
    // On `history` itself, so that one variable has one option (and one LITBENCH_HISTORY); given after the subcommand too.
    add_history_option(sub, o->file, "to read or import into");
    for (CLI::App* command : {import, list, show, changes}) command->fallthrough();
    for (CLI::App* command : {list, show, changes}) command->add_flag("--json", o->json, "print JSON instead of text");
    return {sub, [o, import, list, show] {
                if (import->parsed()) return import_folders(*o);
                if (list->parsed()) return list_runs(*o);
                if (show->parsed()) return show_case(*o);
                return list_changes(*o);
            }};
}

}  // namespace litbench::cli
