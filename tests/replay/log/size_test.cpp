// A full 600 s match (36,000 frames, both teams tick each frame) fits the 40 MB budget.
#include <sqlite3.h>

#include <chrono>
#include <iostream>

#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

constexpr int kFullMatchFrames = 36000;
constexpr std::uintmax_t kBudgetBytes = 40'000'000;

void print_table_sizes(const std::string& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) return;
  sqlite3_stmt* s = nullptr;
  // dbstat is compiled into Debian's SQLite; without it there is simply no breakdown.
  if (sqlite3_prepare_v2(db,
                         "SELECT name, sum(pgsize), sum(payload), count(*) FROM dbstat "
                         "GROUP BY name ORDER BY sum(pgsize) DESC",
                         -1, &s, nullptr) == SQLITE_OK) {
    while (sqlite3_step(s) == SQLITE_ROW)
      std::cout << "  " << sqlite3_column_text(s, 0) << ": " << sqlite3_column_int64(s, 1)
                << " bytes in " << sqlite3_column_int64(s, 3) << " pages, payload "
                << sqlite3_column_int64(s, 2) << "\n";
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
}

TEST(MatchLogSize, FullMatchUnder40MB) {
  TempDir dir;
  const std::string path = dir.file("full.vsslog");
  const auto t0 = std::chrono::steady_clock::now();
  const WrittenMatch w = write_synthetic_match(path, kFullMatchFrames, {.seed = 600});
  const auto t1 = std::chrono::steady_clock::now();
  const std::uintmax_t size = file_size(path);

  std::size_t nodes = 0, calls = 0, points = 0;
  for (const auto& traces : w.traces)
    for (const auto& t : traces)
      for (const auto& r : t.robots) {
        nodes += r.nodes.size();
        calls += r.rrt_calls.size();
        for (const auto& c : r.rrt_calls) points += c.path_m.size();
      }
  std::cout << "full match: " << kFullMatchFrames << " frames, " << 2 * kFullMatchFrames
            << " traces, " << nodes << " node ticks, " << calls << " RRT calls, " << points
            << " path points\n"
            << "log size: " << size << " bytes (" << size / 1e6 << " MB), "
            << static_cast<double>(size) / kFullMatchFrames << " bytes a frame\n"
            << "generate + write + close: " << std::chrono::duration<double>(t1 - t0).count()
            << " s\n";
  print_table_sizes(path);
  EXPECT_LT(size, kBudgetBytes);

  const auto t2 = std::chrono::steady_clock::now();
  const auto reader = MatchLogReader::open(path);
  const auto t3 = std::chrono::steady_clock::now();
  std::int64_t frames = 0, traces = 0;
  reader.for_each_frame([&](const Frame&) { ++frames; });
  reader.for_each_trace(TeamColor::Blue, [&](const TickTrace&) { ++traces; });
  const auto t4 = std::chrono::steady_clock::now();
  std::cout << "open (scans the whole file): " << std::chrono::duration<double>(t3 - t2).count()
            << " s; for_each_frame + for_each_trace(blue): "
            << std::chrono::duration<double>(t4 - t3).count() << " s\n";
  EXPECT_EQ(reader.last_frame(), kFullMatchFrames - 1);
  EXPECT_EQ(frames, kFullMatchFrames);
  EXPECT_EQ(traces, kFullMatchFrames);
  EXPECT_TRUE(reader.damage().empty());
  // Spot checks that the big file is right, not only small.
  for (int i : {0, 12345, kFullMatchFrames - 1}) {
    EXPECT_EQ(*reader.frame(i), w.frames[i]);
    expect_same_trace(w.traces[1][i], *reader.trace(TeamColor::Yellow, i));
  }
}

}  // namespace
}  // namespace vsss::replay::test
