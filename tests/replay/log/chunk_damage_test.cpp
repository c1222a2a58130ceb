// Format 2 keeps the blobs of about a second of match in one chunk, compressed and checksummed
// (replay/log_chunk.h): a byte altered anywhere in a chunk, in a place where the compressed data
// still decompresses or in a blob that still decodes, is caught by the checksum before anything
// is decoded, reported, and costs exactly that chunk's frames; every other frame reads exactly.
#include <sqlite3.h>

#include "replay/log_chunk.h"
#include "replay/log_codec.h"
#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

constexpr int kChunkedFrames = 600;  // ten chunks of 60 frames

struct StoredChunkRow {
  std::int64_t first_frame = 0, last_frame = 0, codec = 0, raw_bytes = 0;
  std::uint64_t xxh64 = 0;
  std::string data;
};

StoredChunkRow read_chunk_row(const std::string& path, std::int64_t chunk) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db,
                               "SELECT first_frame, last_frame, codec, raw_bytes, xxh64, data "
                               "FROM chunks WHERE chunk = ?1",
                               -1, &s, nullptr),
            SQLITE_OK);
  sqlite3_bind_int64(s, 1, chunk);
  StoredChunkRow r;
  if (sqlite3_step(s) == SQLITE_ROW) {
    r.first_frame = sqlite3_column_int64(s, 0);
    r.last_frame = sqlite3_column_int64(s, 1);
    r.codec = sqlite3_column_int64(s, 2);
    r.raw_bytes = sqlite3_column_int64(s, 3);
    r.xxh64 = static_cast<std::uint64_t>(sqlite3_column_int64(s, 4));
    r.data.assign(static_cast<const char*>(sqlite3_column_blob(s, 5)),
                  static_cast<std::size_t>(sqlite3_column_bytes(s, 5)));
  } else {
    ADD_FAILURE() << "no chunk " << chunk;
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return r;
}

// Overwrites a chunk's data, leaving its checksum as it was (a disk or a copy altering bytes).
void overwrite_chunk_data(const std::string& path, std::int64_t chunk, const std::string& data) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "UPDATE chunks SET data = ?1 WHERE chunk = ?2", -1, &s, nullptr),
            SQLITE_OK);
  sqlite3_bind_blob(s, 1, data.data(), static_cast<int>(data.size()), SQLITE_TRANSIENT);
  sqlite3_bind_int64(s, 2, chunk);
  EXPECT_EQ(sqlite3_step(s), SQLITE_DONE);
  sqlite3_finalize(s);
  sqlite3_close(db);
}

class MatchLogChunkDamage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    original_ = dir_->file("original.vsslog");
    written_ = new WrittenMatch(write_synthetic_match(original_, kChunkedFrames, {.seed = 9}));
  }
  static void TearDownTestSuite() {
    delete written_;
    delete dir_;
  }

  std::string copy() const {
    const std::string path = dir_->file("damaged.vsslog");
    std::filesystem::copy_file(original_, path, std::filesystem::copy_options::overwrite_existing);
    return path;
  }

  // Chunk 3's frames are gone, reported with the checksum; every other frame and trace is
  // exactly what was written.
  static void expect_only_chunk_lost(const std::string& path, const StoredChunkRow& lost) {
    const auto reader = MatchLogReader::open(path);
    const auto damage = reader.damage();
    ASSERT_EQ(damage.size(), 1u) << (damage.empty() ? "no damage reported" : damage[1]);
    EXPECT_EQ(damage[0], "chunks: chunk 3 (frames " + std::to_string(lost.first_frame) + " to " +
                             std::to_string(lost.last_frame) +
                             ") damaged (checksum mismatch), its frames are lost");
    const WrittenMatch& w = *written_;
    for (int i = 0; i < kChunkedFrames; ++i) {
      SCOPED_TRACE("frame " + std::to_string(i));
      const bool in_lost = i >= lost.first_frame && i <= lost.last_frame;
      const auto f = reader.frame(i);
      ASSERT_EQ(f.has_value(), !in_lost);
      if (f) expect_same_frame(w.frames[i], *f);
      for (int team = 0; team < 2; ++team) {
        const auto t = reader.trace(static_cast<TeamColor>(team), i);
        ASSERT_EQ(t.has_value(), !in_lost);
        if (t) expect_same_trace(w.traces[team][i], *t);
      }
    }
    EXPECT_EQ(reader.last_frame(), kChunkedFrames - 1);
    EXPECT_EQ(reader.frame_count(), kChunkedFrames - (lost.last_frame - lost.first_frame + 1));
  }

  static TempDir* dir_;
  static std::string original_;
  static WrittenMatch* written_;
};

TempDir* MatchLogChunkDamage::dir_ = nullptr;
std::string MatchLogChunkDamage::original_;
WrittenMatch* MatchLogChunkDamage::written_ = nullptr;

TEST_F(MatchLogChunkDamage, ChunksOfASecondEachWithTheirChecksum) {
  const auto reader = MatchLogReader::open(original_);
  EXPECT_TRUE(reader.damage().empty());
  for (std::int64_t c = 0; c < 10; ++c) {
    const StoredChunkRow r = read_chunk_row(original_, c);
    EXPECT_EQ(r.first_frame, 60 * c);
    EXPECT_EQ(r.last_frame, 60 * c + 59);
    EXPECT_EQ(r.codec, detail::kChunkCodecBitBlobs);
    EXPECT_EQ(r.xxh64, detail::chunk_checksum(c, r.data));
  }
}

// Every byte position tried in turn would be slow: a spread of them, the zstd header's and the
// last included.
TEST_F(MatchLogChunkDamage, AFlippedByteInTheCompressedDataLosesOnlyThatChunk) {
  const StoredChunkRow r = read_chunk_row(original_, 3);
  const std::size_t n = r.data.size();
  for (const std::size_t at : {std::size_t{0}, std::size_t{5}, n / 3, n / 2, n - 1}) {
    SCOPED_TRACE("byte " + std::to_string(at) + " of " + std::to_string(n));
    const std::string path = copy();
    std::string data = r.data;
    data[at] = static_cast<char>(data[at] ^ 0x10);
    overwrite_chunk_data(path, 3, data);
    expect_only_chunk_lost(path, r);
  }
}

// The worst case: a blob altered so that it still decodes (one bit of a coordinate's mantissa),
// compressed again so that the chunk decompresses cleanly. Only the checksum can tell, and does.
TEST_F(MatchLogChunkDamage, ABlobAlteredButStillDecodingIsDamageNotData) {
  const StoredChunkRow r = read_chunk_row(original_, 3);
  std::string raw;
  const auto items = detail::open_chunk(3, r.codec, r.xxh64, r.raw_bytes, r.data, raw, 1 << 30);
  ASSERT_FALSE(items.empty());
  ASSERT_EQ(items[0].kind, detail::ChunkItemKind::Frame);
  // The last byte of the chunk's first frame blob: low mantissa bits of its last coordinate.
  std::string altered(items[0].blob);
  altered.back() = static_cast<char>(altered.back() ^ 0x01);
  // It decodes, to another frame: without a checksum the reader would have taken it.
  const std::int64_t number = items[0].frame;
  detail::FrameColumns cols;
  detail::BitWriter w;
  detail::encode_frame(written_->frames[number], cols, w);
  ASSERT_EQ(w.bytes(), items[0].blob);
  const Frame wrong = detail::decode_frame(number, cols, altered);
  EXPECT_NE(wrong, written_->frames[number]);
  // Compressed again as the writer does; the row keeps the original chunk's checksum.
  detail::ChunkBuilder rebuilt;
  for (std::size_t i = 0; i < items.size(); ++i)
    rebuilt.add(items[i].kind, items[i].frame, i == 0 ? std::string_view(altered) : items[i].blob);
  const detail::StoredChunk again = rebuilt.finish(3, 3);
  const std::string path = copy();
  overwrite_chunk_data(path, 3, again.data);
  expect_only_chunk_lost(path, r);
}

TEST_F(MatchLogChunkDamage, AnAlteredChecksumLosesOnlyThatChunk) {
  const StoredChunkRow r = read_chunk_row(original_, 3);
  const std::string path = copy();
  sql(path, "UPDATE chunks SET xxh64 = xxh64 + 1 WHERE chunk = 3");
  expect_only_chunk_lost(path, r);
}

// A chunk's row copied over another's, checksum and all, is caught: the checksum is seeded with
// the chunk's number.
TEST_F(MatchLogChunkDamage, AChunkCopiedOverAnotherLosesOnlyThatChunk) {
  const StoredChunkRow r = read_chunk_row(original_, 3);
  const std::string path = copy();
  sql(path,
      "UPDATE chunks SET (first_frame, last_frame, items, raw_bytes, xxh64, data) = (SELECT "
      "first_frame, last_frame, items, raw_bytes, xxh64, data FROM chunks WHERE chunk = 4) "
      "WHERE chunk = 3");
  const auto reader = MatchLogReader::open(path);
  ASSERT_FALSE(reader.damage().empty());
  EXPECT_NE(reader.damage()[0].find("chunk 3"), std::string::npos) << reader.damage()[0];
  EXPECT_NE(reader.damage()[0].find("checksum mismatch"), std::string::npos) << reader.damage()[0];
  for (std::int64_t i = r.first_frame; i <= r.last_frame; ++i) EXPECT_FALSE(reader.frame(i));
  for (std::int64_t i = 240; i < 300; ++i) EXPECT_TRUE(reader.frame(i)) << i;
}

}  // namespace
}  // namespace vsss::replay::test
