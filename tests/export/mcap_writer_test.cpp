// The MCAP writer's record layout, read back here byte by byte (mcap.dev/spec): the magic, the
// header, the chunks and their CRCs against zlib's crc32, the message indexes, the chunk bound,
// the summary with its offsets, and the footer's CRC. tests/mcap/ checks whole exports with an
// independent reader (@mcap/core).
#include <gtest/gtest.h>
#include <zlib.h>
#include <zstd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "export/mcap_writer.h"

namespace vsss::mcap {
namespace {

struct Reader {
  const std::string& b;
  std::size_t at = 0;
  std::uint64_t uint(int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b.at(at + i))) << (8 * i);
    at += static_cast<std::size_t>(bytes);
    return v;
  }
  std::string bytes(std::size_t n) {
    std::string s = b.substr(at, n);
    at += n;
    return s;
  }
  std::string str() { return bytes(uint(4)); }
};

struct Record {
  std::uint8_t op = 0;
  std::size_t offset = 0;  // of the opcode
  std::string content;
};

std::vector<Record> records(const std::string& bytes, std::size_t from, std::size_t to) {
  std::vector<Record> out;
  Reader r{bytes, from};
  while (r.at < to) {
    Record rec;
    rec.offset = r.at;
    rec.op = static_cast<std::uint8_t>(r.uint(1));
    rec.content = r.bytes(r.uint(8));
    out.push_back(std::move(rec));
  }
  return out;
}

std::uint32_t zlib_crc(const std::string& s) {
  return static_cast<std::uint32_t>(
      ::crc32(0, reinterpret_cast<const Bytef*>(s.data()), static_cast<uInt>(s.size())));
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class McapWriterTest : public ::testing::Test {
 protected:
  std::string path_ =
      (std::filesystem::temp_directory_path() /
       ("mcap_writer_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".mcap"))
          .string();
  void TearDown() override { std::filesystem::remove(path_); }

  // 40 messages of 300 bytes on two channels, 10 ms apart, in chunks of at most 1000 bytes.
  McapStatistics write_small(std::size_t chunk_bytes_max = 1000) {
    McapWriterOptions o;
    o.chunk_bytes_max = chunk_bytes_max;
    o.library = "test";
    McapWriter w(path_, o);
    const auto schema = w.add_schema("s", "jsonschema", "{}");
    const auto a = w.add_channel(schema, "/a", "json", {{"k", "v"}});
    const auto b = w.add_channel(schema, "/b", "json");
    for (int i = 0; i < 40; ++i)
      w.write_message(i % 2 ? b : a, 10'000'000ull * i, 10'000'000ull * i,
                      std::string(300, static_cast<char>('a' + i % 26)));
    return w.finish();
  }
};

TEST_F(McapWriterTest, MagicHeaderAndFooterFrameTheFile) {
  write_small();
  const std::string f = read_all(path_);
  ASSERT_GT(f.size(), 16u);
  EXPECT_EQ(f.substr(0, 8), std::string(kMagic));
  EXPECT_EQ(f.substr(f.size() - 8), std::string(kMagic));
  const auto recs = records(f, 8, f.size() - 8);
  ASSERT_FALSE(recs.empty());
  EXPECT_EQ(recs.front().op, static_cast<std::uint8_t>(Opcode::Header));
  Reader h{recs.front().content};
  EXPECT_EQ(h.str(), "");
  EXPECT_EQ(h.str(), "test");
  EXPECT_EQ(recs.back().op, static_cast<std::uint8_t>(Opcode::Footer));
  EXPECT_EQ(recs.back().content.size(), 20u);
}

TEST_F(McapWriterTest, ChunksStayWithinTheBoundAndTheirCrcsAreZlibs) {
  const McapStatistics s = write_small(1000);
  const std::string f = read_all(path_);
  int chunks = 0, messages = 0;
  for (const Record& rec : records(f, 8, f.size() - 8)) {
    if (rec.op != static_cast<std::uint8_t>(Opcode::Chunk)) continue;
    ++chunks;
    Reader c{rec.content};
    const auto start = c.uint(8), end = c.uint(8), size = c.uint(8);
    const auto crc = static_cast<std::uint32_t>(c.uint(4));
    EXPECT_EQ(c.str(), "zstd");
    const std::string compressed = c.bytes(c.uint(8));
    std::string plain(size, '\0');
    ASSERT_EQ(ZSTD_decompress(plain.data(), plain.size(), compressed.data(), compressed.size()),
              size);
    EXPECT_LE(size, 1000u);
    EXPECT_EQ(crc, zlib_crc(plain));
    EXPECT_LE(start, end);
    for (const Record& inner : records(plain, 0, plain.size()))
      if (inner.op == static_cast<std::uint8_t>(Opcode::Message)) ++messages;
  }
  EXPECT_EQ(messages, 40);
  EXPECT_EQ(chunks, static_cast<int>(s.chunk_count));
  EXPECT_GT(chunks, 10);  // 40 x 331 bytes, three to a 1000-byte chunk
  EXPECT_LE(s.largest_chunk_bytes, 1000u);
}

TEST_F(McapWriterTest, AMessageOverTheBoundGetsAChunkOfItsOwn) {
  McapWriterOptions o;
  o.chunk_bytes_max = 100;
  McapWriter w(path_, o);
  const auto ch = w.add_channel(w.add_schema("s", "jsonschema", "{}"), "/a", "json");
  w.write_message(ch, 1, 1, std::string(500, 'x'));
  w.write_message(ch, 2, 2, std::string(500, 'y'));
  EXPECT_EQ(w.finish().chunk_count, 2u);
}

TEST_F(McapWriterTest, MessageIndexesPointAtTheirMessagesInTheChunk) {
  write_small(1000);
  const std::string f = read_all(path_);
  const auto recs = records(f, 8, f.size() - 8);
  std::string plain;
  int checked = 0;
  for (const Record& rec : recs) {
    if (rec.op == static_cast<std::uint8_t>(Opcode::Chunk)) {
      Reader c{rec.content};
      c.uint(8);
      c.uint(8);
      const auto size = c.uint(8);
      c.uint(4);
      c.str();
      const std::string compressed = c.bytes(c.uint(8));
      plain.assign(size, '\0');
      ZSTD_decompress(plain.data(), plain.size(), compressed.data(), compressed.size());
    } else if (rec.op == static_cast<std::uint8_t>(Opcode::MessageIndex)) {
      Reader m{rec.content};
      const auto channel = m.uint(2);
      const auto n = m.uint(4) / 16;
      for (std::uint64_t i = 0; i < n; ++i) {
        const auto time = m.uint(8), offset = m.uint(8);
        Reader msg{plain, offset};
        ASSERT_EQ(msg.uint(1), static_cast<std::uint64_t>(Opcode::Message));
        msg.uint(8);
        EXPECT_EQ(msg.uint(2), channel);
        msg.uint(4);
        EXPECT_EQ(msg.uint(8), time);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 40);
}

TEST_F(McapWriterTest, SummaryStatisticsAndFooterCrcAreConsistent) {
  write_small(1000);
  const std::string f = read_all(path_);
  const std::size_t footer_at = f.size() - 8 - (1 + 8 + 20);
  Reader ft{f, footer_at + 9};
  const auto summary_start = ft.uint(8), summary_offset_start = ft.uint(8);
  const auto summary_crc = static_cast<std::uint32_t>(ft.uint(4));
  EXPECT_EQ(summary_crc, zlib_crc(f.substr(summary_start, footer_at + 9 + 16 - summary_start)));

  // The data end, just before the summary, holds the CRC of everything before it.
  const auto data = records(f, 8, summary_start);
  ASSERT_EQ(data.back().op, static_cast<std::uint8_t>(Opcode::DataEnd));
  EXPECT_EQ(Reader{data.back().content}.uint(4), zlib_crc(f.substr(0, data.back().offset)));

  std::map<std::uint8_t, int> kinds;
  for (const Record& rec : records(f, summary_start, summary_offset_start)) ++kinds[rec.op];
  EXPECT_EQ(kinds[static_cast<std::uint8_t>(Opcode::Schema)], 1);
  EXPECT_EQ(kinds[static_cast<std::uint8_t>(Opcode::Channel)], 2);
  EXPECT_EQ(kinds[static_cast<std::uint8_t>(Opcode::Statistics)], 1);
  EXPECT_GT(kinds[static_cast<std::uint8_t>(Opcode::ChunkIndex)], 10);
  for (const Record& rec : records(f, summary_start, summary_offset_start)) {
    if (rec.op != static_cast<std::uint8_t>(Opcode::Statistics)) continue;
    Reader s{rec.content};
    EXPECT_EQ(s.uint(8), 40u);  // messages
    EXPECT_EQ(s.uint(2), 1u);   // schemas
    EXPECT_EQ(s.uint(4), 2u);   // channels
    s.uint(4);
    s.uint(4);
    s.uint(4);
    EXPECT_EQ(s.uint(8), 0u);
    EXPECT_EQ(s.uint(8), 390'000'000u);
  }
  // Each summary offset names a group of records of its opcode.
  int groups = 0;
  for (const Record& rec : records(f, summary_offset_start, footer_at)) {
    ASSERT_EQ(rec.op, static_cast<std::uint8_t>(Opcode::SummaryOffset));
    Reader o{rec.content};
    const auto op = o.uint(1), start = o.uint(8), length = o.uint(8);
    for (const Record& g : records(f, start, start + length)) EXPECT_EQ(g.op, op);
    ++groups;
  }
  EXPECT_EQ(groups, 4);
}

TEST_F(McapWriterTest, RefusesTimeGoingBackAndUnknownChannels) {
  McapWriter w(path_);
  const auto ch = w.add_channel(w.add_schema("s", "jsonschema", "{}"), "/a", "json");
  w.write_message(ch, 5, 5, "x");
  EXPECT_THROW(w.write_message(ch, 4, 4, "x"), std::logic_error);
  EXPECT_THROW(w.write_message(7, 6, 6, "x"), std::logic_error);
  w.finish();
}

TEST(Crc32Of, IsZlibsIeeeCrc) {
  EXPECT_EQ(crc32_of("123456789"), 0xCBF43926u);  // the CRC-32 check value
  EXPECT_EQ(crc32_of("6789", crc32_of("12345")), 0xCBF43926u);
}

}  // namespace
}  // namespace vsss::mcap
