#include "history/history_store.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "core/hash.hpp"
#include "measure/statistics.hpp"
#include "results/compare_runs.hpp"

namespace litbench {
namespace {

constexpr const char* schema = R"(
CREATE TABLE devices(id INTEGER PRIMARY KEY, key TEXT NOT NULL UNIQUE, renderer TEXT, driver TEXT, gl_version TEXT,
                     cpu_model TEXT, cpu_cores INTEGER, gpu_vendor TEXT, gpu_device TEXT);
CREATE TABLE runs(id INTEGER PRIMARY KEY, device_id INTEGER NOT NULL REFERENCES devices(id), source_key TEXT NOT NULL UNIQUE,
                  source TEXT, date TEXT, git_commit TEXT, settings_key TEXT, settings TEXT, anchor_hash TEXT,
                  anchor_ns REAL, anchor_low_ns REAL, anchor_high_ns REAL);
CREATE TABLE cases(run_id INTEGER NOT NULL REFERENCES runs(id), case_id TEXT NOT NULL, family TEXT, variant TEXT, baseline TEXT,
                   source_hash TEXT, baseline_hash TEXT, median_ns REAL, visit_medians TEXT, ratio REAL, ratio_low REAL,
                   ratio_high REAL, anchor_ratio REAL, anchor_low REAL, anchor_high REAL, PRIMARY KEY(run_id, case_id));
CREATE INDEX cases_by_case ON cases(case_id, run_id);
CREATE INDEX runs_by_device ON runs(device_id, settings_key);
)";

std::string hex(std::uint64_t hash) { return fmt::format("{:016x}", hash); }

// Per visit, the median of its samples: what a run says about each stretch it measured.
std::string visit_medians(const CaseResult& c) {
    if (c.samples_ns.empty()) return "[]";
    const Clusters visits = c.sample_visits.size() == c.samples_ns.size() ? split_by_cluster(c.samples_ns, c.sample_visits)
                                                                          : Clusters{c.samples_ns};
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : visits) out.push_back(median(v));
    return out.dump();
}

// Which run this is: its context names it (date, host, shard, settings), the history's own key left out.
std::string source_key(const RunResults& run) {
    nlohmann::json context = to_json(run.context);
    context.erase("history");
    return hex(fnv1a_64(context.dump()));
}

void create_or_check_schema(Database& db) {
    const std::string check = db.scalar("PRAGMA quick_check");
    if (check != "ok") throw HistoryError(fmt::format("{}: the history is damaged ({}): move it away to start a new one", db.file().string(), check));
    db.scalar("PRAGMA journal_mode=WAL");
    Transaction transaction(db);
    const int version = std::stoi(db.scalar("PRAGMA user_version"));
    if (version > history_schema_version)
        throw HistoryError(fmt::format("{}: history schema version {} is newer than this litbench writes ({}): update litbench",
                                       db.file().string(), version, history_schema_version));
    if (version == 0) {
        db.exec(schema);
        db.exec(fmt::format("PRAGMA user_version = {}", history_schema_version));
    }
    transaction.commit();
}

}  // namespace

std::string DeviceIdentity::key() const {
    return hex(fnv1a_64(fmt::format("{}\n{}\n{}\n{}\n{}\n{}\n{}", renderer, driver, gl_version, cpu_model, cpu_cores, gpu_vendor, gpu_device)));
}

DeviceIdentity device_of(const RunContext& c) {
    return {.renderer = c.gl_renderer, .driver = c.driver, .gl_version = c.gl_version, .cpu_model = c.cpu_model,
            .gpu_vendor = c.gl_vendor, .gpu_device = c.egl_device, .cpu_cores = c.num_cpus};
}

std::string device_key(const RunContext& context) { return device_of(context).key(); }
std::string settings_key(const RunContext& context) { return hex(fnv1a_64(judging_settings(context).dump())); }

HistoryStore::HistoryStore(const std::filesystem::path& file) : db_(file) { create_or_check_schema(db_); }

std::int64_t HistoryStore::device_row(const DeviceIdentity& d) {
    Statement insert = db_.prepare(
        "INSERT OR IGNORE INTO devices(key, renderer, driver, gl_version, cpu_model, cpu_cores, gpu_vendor, gpu_device) "
        "VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, d.key()).bind(2, d.renderer).bind(3, d.driver).bind(4, d.gl_version).bind(5, d.cpu_model);
    insert.bind(6, std::int64_t{d.cpu_cores}).bind(7, d.gpu_vendor).bind(8, d.gpu_device).step();
    Statement select = db_.prepare("SELECT id FROM devices WHERE key = ?");
    select.bind(1, d.key()).step();
    return select.integer(0);
}

bool HistoryStore::append(const RunResults& run, const std::string& source) {
    if (std::ranges::all_of(run.cases, &CaseResult::reused)) return false;  // a run that measured nothing says nothing of the machine
    Transaction transaction(db_);
    Statement seen = db_.prepare("SELECT 1 FROM runs WHERE source_key = ?");
    if (seen.bind(1, source_key(run)).step()) return false;
    const AnchorRecord anchor = run.context.anchor.value_or(AnchorRecord{});
    Statement insert_run = db_.prepare(
        "INSERT INTO runs(device_id, source_key, source, date, git_commit, settings_key, settings, anchor_hash, anchor_ns, "
        "anchor_low_ns, anchor_high_ns) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert_run.bind(1, device_row(device_of(run.context))).bind(2, source_key(run)).bind(3, source).bind(4, run.context.date);
    insert_run.bind(5, run.context.git_commit).bind(6, settings_key(run.context)).bind(7, judging_settings(run.context).dump());
    insert_run.bind(8, anchor.hash).bind(9, anchor.median_ns).bind(10, anchor.ci_low_ns);
    insert_run.bind(11, anchor.ci_high_ns).step();
    const std::int64_t run_id = db_.last_insert_id();
    Statement insert_case = db_.prepare(
        "INSERT INTO cases(run_id, case_id, family, variant, baseline, source_hash, baseline_hash, median_ns, visit_medians, ratio, "
        "ratio_low, ratio_high, anchor_ratio, anchor_low, anchor_high) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (const CaseResult& c : run.cases) {
        if (c.reused) continue;
        const auto baseline = std::ranges::find(run.cases, c.baseline, &CaseResult::id);
        insert_case.bind(1, run_id).bind(2, c.id).bind(3, c.family).bind(4, c.variant).bind(5, c.baseline).bind(6, c.source_hash);
        insert_case.bind(7, baseline == run.cases.end() ? std::string() : baseline->source_hash).bind(8, c.median_ns);
        insert_case.bind(9, visit_medians(c)).bind(10, c.ratio).bind(11, c.ratio_low).bind(12, c.ratio_high).bind(13, c.anchor ? c.anchor->ratio : 0.0);
        // The store keeps 0 for no anchor, as its older rows have it.
        insert_case.bind(14, c.anchor ? c.anchor->low : 0.0).bind(15, c.anchor ? c.anchor->high : 0.0).step();
        insert_case.reset();
    }
    transaction.commit();
    return true;
}

std::vector<StoredRun> HistoryStore::runs(const std::string& device) const {
    Statement query = db_.prepare(
        "SELECT r.id, r.date, r.git_commit, r.source, d.key, d.renderer, r.anchor_hash, r.anchor_ns, "
        "(SELECT COUNT(*) FROM cases c WHERE c.run_id = r.id) FROM runs r JOIN devices d ON d.id = r.device_id "
        "WHERE ? = '' OR d.key = ? ORDER BY r.id");
    query.bind(1, device).bind(2, device);
    std::vector<StoredRun> out;
    while (query.step())
        out.push_back({.id = query.integer(0), .date = query.text(1), .commit = query.text(2), .source = query.text(3),
                       .device_key = query.text(4), .renderer = query.text(5), .anchor_hash = query.text(6),
                       .anchor_ns = query.real(7), .cases = query.integer(8)});
    return out;
}

std::vector<CasePoint> HistoryStore::points(const PointFilter& filter) const {
    Statement query = db_.prepare(
        "SELECT r.id, r.date, r.git_commit, d.key, r.settings_key, c.case_id, c.family, c.source_hash, c.baseline_hash, r.anchor_hash, "
        "c.median_ns, c.ratio, c.ratio_low, c.ratio_high, c.anchor_ratio, r.anchor_ns "
        "FROM cases c JOIN runs r ON r.id = c.run_id JOIN devices d ON d.id = r.device_id "
        "WHERE (?1 = '' OR d.key = ?1) AND (?2 = '' OR r.settings_key = ?2) AND (?3 = '' OR c.case_id = ?3) "
        "ORDER BY d.key, r.settings_key, c.case_id, r.id");
    query.bind(1, filter.device_key.value_or("")).bind(2, filter.settings_key.value_or("")).bind(3, filter.case_id.value_or(""));
    std::vector<CasePoint> out;
    while (query.step())
        out.push_back({.run = query.integer(0), .date = query.text(1), .commit = query.text(2), .device_key = query.text(3),
                       .settings_key = query.text(4), .case_id = query.text(5), .family = query.text(6), .source_hash = query.text(7),
                       .baseline_hash = query.text(8), .anchor_hash = query.text(9), .median_ns = query.real(10),
                       .ratio = query.real(11), .ratio_low = query.real(12), .ratio_high = query.real(13),
                       .anchor_ratio = query.real(14), .run_anchor_ns = query.real(15)});
    return out;
}

}  // namespace litbench
