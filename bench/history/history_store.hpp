#pragma once
// Every run remembered, per device: an SQLite database (results/history.sqlite
// by default) that `run`, `merge` and `history import` append to. One row per
// run (its device, commit, settings and anchor time) and one per measured case
// (per-visit medians, the ratio to its baseline with its interval, the anchor
// ratio, its and its baseline's source hashes).
//
// Safe for concurrent writers: WAL journal (readers never block the writer),
// a busy timeout, and each run in one IMMEDIATE transaction, so a run that
// fails while being stored leaves the database as it was. The layout is
// versioned with PRAGMA user_version; a damaged file is a HistoryError naming it.
// See https://sqlite.org/wal.html and https://sqlite.org/pragma.html.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "history/sqlite_database.hpp"
#include "results/run_results.hpp"

namespace litbench {

// user_version of the layout this litbench writes; a newer file is refused.
inline constexpr int history_schema_version = 1;

// The machine a run measured: results of different devices never share a series.
struct DeviceIdentity {
    std::string renderer, driver, gl_version, cpu_model, gpu_vendor, gpu_device;
    int cpu_cores = 0;
    std::string key() const;  // a hash of all of the above
};
DeviceIdentity device_of(const RunContext& context);

// Of a run's context: its device's key and a hash of its judging settings.
std::string device_key(const RunContext& context);
std::string settings_key(const RunContext& context);

struct StoredRun {
    std::int64_t id = 0;
    std::string date, commit, source, device_key, renderer, anchor_hash;
    double anchor_ns = 0;  // 0 where the run had no anchor
    std::int64_t cases = 0;
};

// One case in one stored run, with what its run says about the machine.
struct CasePoint {
    std::int64_t run = 0;
    std::string date, commit, device_key, settings_key, case_id, family, source_hash, baseline_hash, anchor_hash;
    double median_ns = 0, ratio = 1, ratio_low = 1, ratio_high = 1, anchor_ratio = 0, run_anchor_ns = 0;
};

struct PointFilter {
    std::optional<std::string> device_key, settings_key, case_id;
};

class HistoryStore {
public:
    // Opens or creates the database and checks it (quick_check, user_version).
    explicit HistoryStore(const std::filesystem::path& file);

    // Stores the run's measured cases (reused ones were stored by the run that
    // measured them) in one transaction; false when this run was stored
    // already or measured no case.
    bool append(const RunResults& run, const std::string& source);

    // Oldest first; all devices when `device` is empty.
    std::vector<StoredRun> runs(const std::string& device = "") const;
    // Ordered by device, settings, case, then run.
    std::vector<CasePoint> points(const PointFilter& filter) const;
    const std::filesystem::path& file() const { return db_.file(); }

private:
    std::int64_t device_row(const DeviceIdentity& device);
    Database db_;
};

}  // namespace litbench
