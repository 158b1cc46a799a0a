// The history's store: what it keeps, that it keeps it once, and that
// nothing already stored is lost to concurrent writers, a damaged file or a
// run that fails while it is being stored. Real SQLite files throughout.
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "history/history_store.hpp"
#include "synthetic_run.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

TEST(HistoryStore, KeepsEachRunOnceWithItsDeviceAnchorAndCases) {
    const auto file = lt::temporary_folder("history-store") / "h.sqlite";
    HistoryStore store(file);
    const RunResults run = lt::synthetic_run({.index = 1, .anchor_ns = 6e6, .member_ratio = 0.7});
    EXPECT_TRUE(store.append(run, "run1"));
    EXPECT_FALSE(store.append(run, "run1 again"));  // the same run imported twice
    const std::vector<StoredRun> runs = store.runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].anchor_ns, 6e6);
    EXPECT_EQ(runs[0].commit, "c1");
    EXPECT_EQ(runs[0].cases, 2);
    EXPECT_EQ(runs[0].device_key, device_key(run.context));
    const std::vector<CasePoint> member = store.points({.case_id = "f/member@s"});
    ASSERT_EQ(member.size(), 1u);
    EXPECT_DOUBLE_EQ(member[0].ratio, 0.7);
    EXPECT_EQ(member[0].source_hash, "m");
    EXPECT_EQ(member[0].baseline_hash, "b");
    EXPECT_DOUBLE_EQ(member[0].run_anchor_ns, 6e6);
}

TEST(HistoryStore, ReusedCasesAreNotMeasurementsOfThisRun) {
    HistoryStore store(lt::temporary_folder("history-reused") / "h.sqlite");
    RunResults run = lt::synthetic_run({.index = 1});
    run.cases[0].reused = true;
    EXPECT_TRUE(store.append(run, "run"));
    EXPECT_EQ(store.runs()[0].cases, 1);
    run.cases[1].reused = true;
    run.context.date = "another";
    EXPECT_FALSE(store.append(run, "nothing measured"));
    EXPECT_EQ(store.runs().size(), 1u);
}

TEST(HistoryStore, TwoWritersAtOnceLoseNothing) {
    const auto file = lt::temporary_folder("history-concurrent") / "h.sqlite";
    HistoryStore(file).runs();  // created before the writers race to create it
    const auto writer = [&](int first) {
        HistoryStore store(file);  // a connection of its own, as a second process has
        for (int i = first; i < first + 15; ++i) store.append(lt::synthetic_run({.index = i}), "run");
    };
    std::thread a(writer, 0), b(writer, 100);
    a.join(), b.join();
    EXPECT_EQ(HistoryStore(file).runs().size(), 30u);
    EXPECT_EQ(HistoryStore(file).points({}).size(), 60u);
}

TEST(HistoryStore, ADamagedFileIsAnErrorNamingIt) {
    const auto file = lt::temporary_folder("history-damaged") / "h.sqlite";
    std::ofstream(file) << std::string(8192, 'x');
    try {
        HistoryStore store(file);
        FAIL() << "opened a damaged history";
    } catch (const HistoryError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
    }
}

TEST(HistoryStore, ARunThatFailsWhileStoredLeavesTheHistoryAsItWas) {
    const auto file = lt::temporary_folder("history-failed") / "h.sqlite";
    HistoryStore store(file);
    store.append(lt::synthetic_run({.index = 1}), "good");
    RunResults broken = lt::synthetic_run({.index = 2});
    broken.cases.push_back(broken.cases[1]);  // one case twice: its second row breaks the key half way through the run
    EXPECT_THROW(store.append(broken, "broken"), HistoryError);
    EXPECT_EQ(store.runs().size(), 1u);
    EXPECT_EQ(store.points({}).size(), 2u);
    EXPECT_TRUE(store.append(lt::synthetic_run({.index = 3}), "after"));  // and it still takes runs
}

TEST(HistoryStore, ANewerSchemaIsRefused) {
    const auto file = lt::temporary_folder("history-newer") / "h.sqlite";
    {
        Database db(file);
        db.exec("PRAGMA user_version = 99");
    }
    EXPECT_THROW(HistoryStore{file}, HistoryError);
}
