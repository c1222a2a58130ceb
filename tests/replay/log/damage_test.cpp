// A damaged log never crashes a reader call: a file cut at any byte, a page overwritten with
// garbage. What can be read is read and exact; damage() says what was lost; last_frame() is a
// complete frame.
#include <cstdlib>
#include <random>

#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

constexpr int kFrames = 3000;
constexpr std::uintmax_t kPage = 32768;

class MatchLogDamage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    original_ = dir_->file("original.vsslog");
    written_ = new WrittenMatch(write_synthetic_match(original_, kFrames, {.seed = 5}));
  }
  static void TearDownTestSuite() {
    delete written_;
    delete dir_;
  }

  std::string damaged_copy() const {
    const std::string path = dir_->file("damaged.vsslog");
    std::filesystem::copy_file(original_, path, std::filesystem::copy_options::overwrite_existing);
    return path;
  }

  // Every call of the API works, and everything it returns is what was written.
  static void exercise(const MatchLogReader& reader) {
    const WrittenMatch& w = *written_;
    bool strings_damaged = false;
    for (const auto& d : reader.damage()) strings_damaged |= d.rfind("strings", 0) == 0;
    const std::int64_t last = reader.last_frame();
    if (last >= 0) {
      ASSERT_LT(last, kFrames);
      const auto f = reader.frame(last);
      ASSERT_TRUE(f) << "last_frame " << last << " is not readable";
      for (auto team : {TeamColor::Blue, TeamColor::Yellow})
        ASSERT_TRUE(reader.trace(team, last)) << "last_frame " << last << " lacks a trace";
      EXPECT_LE(reader.first_frame(), last);
      EXPECT_GE(reader.frame_count(), 1);
      EXPECT_LE(reader.frame_count(), last - reader.first_frame() + 1);
    }
    for (int i = 0; i < kFrames + 5; ++i) {
      const auto f = reader.frame(i);
      if (f) expect_same_frame(w.frames[i], *f);
      if (i % 5 == 0) {
        for (int team = 0; team < 2; ++team) {
          const auto t = reader.trace(static_cast<TeamColor>(team), i);
          if (t) expect_same_trace(w.traces[team][i], *t, strings_damaged);
        }
      }
    }
    std::int64_t n = 0;
    reader.for_each_frame([&](const Frame& f) {
      ASSERT_LE(f.number, last);
      expect_same_frame(w.frames[f.number], f);
      ++n;
    });
    EXPECT_EQ(n, reader.frame_count());
    for (int team = 0; team < 2; ++team) {
      reader.for_each_trace(static_cast<TeamColor>(team), [&](const TickTrace& t) {
        ASSERT_LE(t.frame_number, last);
        expect_same_trace(w.traces[team][t.frame_number], t, strings_damaged);
      });
    }
    reader.referee_commands();
    reader.referee_at(last);
    reader.events();
    reader.latency(TeamColor::Blue);
    reader.final_value("score");
    reader.metadata();
    reader.damage();
  }

  static TempDir* dir_;
  static std::string original_;
  static WrittenMatch* written_;
};

TempDir* MatchLogDamage::dir_ = nullptr;
std::string MatchLogDamage::original_;
WrittenMatch* MatchLogDamage::written_ = nullptr;

TEST_F(MatchLogDamage, CleanFileReadsWhole) {
  const auto reader = MatchLogReader::open(original_);
  EXPECT_TRUE(reader.damage().empty());
  EXPECT_EQ(reader.last_frame(), kFrames - 1);
  EXPECT_EQ(reader.frame_count(), kFrames);
}

TEST_F(MatchLogDamage, TruncatedAtManyOffsets) {
  const std::uintmax_t size = file_size(original_);
  ASSERT_GT(size, 20 * kPage);
  std::vector<std::uintmax_t> offsets = {
      0, 1, 99, 100, 4096, kPage - 1, kPage, kPage + 17, 2 * kPage + 5000, size - 1};
  // Twenty more spread over the file, most of them in the middle of a page.
  for (int i = 1; i <= 20; ++i) offsets.push_back(size * i / 21 + (i * 7919) % kPage);
  for (const std::uintmax_t offset : offsets) {
    SCOPED_TRACE("truncated at " + std::to_string(offset) + " of " + std::to_string(size));
    const std::string path = damaged_copy();
    std::filesystem::resize_file(path, offset);
    std::optional<MatchLogReader> reader;
    try {
      reader.emplace(MatchLogReader::open(path));
    } catch (const std::runtime_error& e) {
      // Only a file too short to hold its schema and metadata may be refused, and clearly.
      EXPECT_LT(offset, 8 * kPage) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      continue;
    }
    exercise(*reader);
    if (offset < size - kPage) {
      EXPECT_FALSE(reader->damage().empty());
    }
    // What is physically there is read: the frames lost are those cut off, give or take the
    // two pages (of frames, of ticks) being filled at that point of the match. The first pages
    // hold the schema and the small tables, one page each.
    const std::uintmax_t data_start = 20 * kPage;
    if (offset > data_start + 4 * kPage) {
      const double kept =
          static_cast<double>(offset - data_start) / static_cast<double>(size - data_start);
      EXPECT_GE(reader->last_frame(), static_cast<std::int64_t>(kept * kFrames) - 120)
          << "only " << reader->last_frame() << " frames survive";
    }
  }
}

TEST_F(MatchLogDamage, GarbagePageInTheMiddle) {
  const std::uintmax_t size = file_size(original_);
  const std::string path = damaged_copy();
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    std::mt19937_64 rng(3);
    std::string garbage(kPage, '\0');
    for (auto& c : garbage) c = static_cast<char>(rng());
    f.seekp(static_cast<std::streamoff>((size / kPage / 2) * kPage));
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  const auto reader = MatchLogReader::open(path);
  exercise(reader);
  EXPECT_FALSE(reader.damage().empty());
  // Rows on both sides of the damaged page are still there, and only about a page is lost.
  EXPECT_TRUE(reader.frame(0));
  EXPECT_TRUE(reader.trace(TeamColor::Yellow, 0));
  EXPECT_TRUE(reader.frame(kFrames - 1));
  EXPECT_TRUE(reader.trace(TeamColor::Blue, kFrames - 1));
  EXPECT_EQ(reader.last_frame(), kFrames - 1);
  int frames = 0, traces = 0;
  reader.for_each_frame([&](const Frame&) { ++frames; });
  for (auto team : {TeamColor::Blue, TeamColor::Yellow})
    reader.for_each_trace(team, [&](const TickTrace&) { ++traces; });
  EXPECT_LT(frames + traces, 3 * kFrames);
  EXPECT_GT(frames + traces, 3 * kFrames - 200);
}

// A row whose frame number is so large that its key (frame * 2 + team) would overflow is damage
// like any row whose key does not match its frame (the check overflowed: found by UBSan).
TEST_F(MatchLogDamage, AFrameNumberBeyondTheKeysRangeIsDamage) {
  const std::string path = damaged_copy();
  const std::int64_t frame = 100;
  const auto id = [&](TeamColor team) {
    return std::to_string(frame * 2 + static_cast<int>(team));
  };
  sql(path, "UPDATE ticks SET frame = 9223372036854775807 WHERE id = " + id(TeamColor::Blue));
  sql(path, "UPDATE ticks SET frame = -9223372036854775808 WHERE id = " + id(TeamColor::Yellow));
  const auto reader = MatchLogReader::open(path);
  EXPECT_FALSE(reader.trace(TeamColor::Blue, frame));
  EXPECT_FALSE(reader.trace(TeamColor::Yellow, frame));
  EXPECT_TRUE(reader.trace(TeamColor::Blue, frame + 1));
  int noted = 0;
  for (const auto& d : reader.damage())
    noted += d.find("the row's key does not match its frame and team") != std::string::npos;
  EXPECT_EQ(noted, 2) << ::testing::PrintToString(reader.damage());
}

// The same for the latency table's rows (a live recording's).
TEST(MatchLogKeys, ALatencyRowBeyondTheKeysRangeIsDamage) {
  TempDir dir;
  const std::string path = dir.file("latency.vsslog");
  {
    SyntheticMatch match;
    MatchLogWriter writer(path, match.metadata());
    for (int i = 0; i < 3; ++i) {
      const Frame f = match.next_frame();
      writer.add_frame(f);
      for (auto team : {TeamColor::Blue, TeamColor::Yellow})
        writer.add_trace(team, match.trace(team));
      writer.add_latency(TeamColor::Blue, f.number, 1000, 0);
    }
    writer.close();
  }
  sql(path, "UPDATE latency SET frame = 9223372036854775807 WHERE id = 2");
  const auto reader = MatchLogReader::open(path);
  EXPECT_EQ(reader.latency(TeamColor::Blue).size(), 2u);
  int noted = 0;
  for (const auto& d : reader.damage())
    noted += d.find("latency: frame 1 blue has bad values") == 0;
  EXPECT_EQ(noted, 1) << ::testing::PrintToString(reader.damage());
}

// Garbage anywhere (page header included), of any length: no crash, no exception after open.
// VSSS_LOG_FUZZ_ROUNDS=1000 runs a longer campaign.
TEST_F(MatchLogDamage, GarbageAnywhere) {
  const std::uintmax_t size = file_size(original_);
  const char* rounds_env = std::getenv("VSSS_LOG_FUZZ_ROUNDS");
  const int rounds = rounds_env ? std::atoi(rounds_env) : 12;
  const char* seed_env = std::getenv("VSSS_LOG_FUZZ_SEED");
  std::mt19937_64 rng(seed_env ? std::strtoull(seed_env, nullptr, 10) : 17);
  for (int round = 0; round < rounds; ++round) {
    const std::string path = damaged_copy();
    const std::uintmax_t at = kPage * 2 + rng() % (size - kPage * 3);
    const std::size_t length = 1 + rng() % (2 * kPage);
    SCOPED_TRACE("garbage at " + std::to_string(at) + ", " + std::to_string(length) + " bytes");
    {
      std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
      std::string garbage(length, '\0');
      for (auto& c : garbage) c = static_cast<char>(rng());
      f.seekp(static_cast<std::streamoff>(at));
      f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
    }
    const auto reader = MatchLogReader::open(path);
    exercise(reader);
  }
}

}  // namespace
}  // namespace vsss::replay::test
