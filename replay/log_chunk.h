// A chunk of a format 2 match log (docs/log-format.md, "Chunks"): the frame and trace blobs of
// about a second of match, one after the other, compressed together with zstd and checksummed
// with XXH64, so that a reader detects any altered byte before it decodes anything and loses
// only that chunk's frames. zstd and xxHash appear only in log_chunk.cpp.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vsss::replay::detail {

// How a chunk's items are encoded (chunks.codec): 1, every item a format 1 blob, bit for bit
// (docs/log-format.md, "Blob encoding"). A reader treats another code as damage.
inline constexpr int kChunkCodecBitBlobs = 1;

// What a chunk item is: a frame's robots blob, or one team's trace blob (TeamColor's code + 1).
enum class ChunkItemKind : std::uint8_t { Frame = 0, BlueTick = 1, YellowTick = 2 };

struct ChunkItem {
  ChunkItemKind kind = ChunkItemKind::Frame;
  std::int64_t frame = 0;
  std::string_view blob;  // into the decompressed chunk
};

// A chunk as stored: the row of the `chunks` table.
struct StoredChunk {
  std::int64_t first_frame = 0, last_frame = 0;
  std::int64_t items = 0;
  int codec = kChunkCodecBitBlobs;
  std::int64_t raw_bytes = 0;  // decompressed
  std::uint64_t xxh64 = 0;     // of `data`, seeded with the chunk's number
  std::string data;            // zstd frame
};

// The chunk being recorded. Items are appended in recording order; a frame item may come after
// the traces of an earlier frame (the writer hands frames and traces over as they come).
class ChunkBuilder {
 public:
  void add(ChunkItemKind kind, std::int64_t frame, std::string_view blob);
  bool empty() const { return items_ == 0; }
  std::int64_t raw_bytes() const { return static_cast<std::int64_t>(raw_.size()); }
  std::int64_t first_frame() const { return first_; }
  // Compresses what was added so far into a chunk numbered `number`; adding goes on.
  StoredChunk compress(std::int64_t number, int zstd_level) const;
  // compress(), and starts a new chunk.
  StoredChunk finish(std::int64_t number, int zstd_level);

 private:
  std::string raw_;
  std::int64_t items_ = 0;
  std::int64_t base_ = 0;  // the first item's frame, which the others are written against
  std::int64_t first_ = 0, last_ = 0;
};

// The checksum a stored chunk must carry.
std::uint64_t chunk_checksum(std::int64_t number, std::string_view data);

// Splits a decompressed chunk into its items (views into `raw`); throws DecodeError when an item
// does not fit.
std::vector<ChunkItem> split_chunk(std::string_view raw);

// Checks the checksum, decompresses into `raw` (at most `max_raw_bytes`) and splits it into
// its items; throws DecodeError saying what is wrong (a checksum that does not match, a size
// or an item that does not fit).
std::vector<ChunkItem> open_chunk(std::int64_t number, std::int64_t codec, std::uint64_t xxh64,
                                  std::int64_t raw_bytes, std::string_view data, std::string& raw,
                                  std::int64_t max_raw_bytes);

}  // namespace vsss::replay::detail
