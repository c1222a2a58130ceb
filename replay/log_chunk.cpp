#include "replay/log_chunk.h"

#include <xxhash.h>
#include <zstd.h>

#include <algorithm>
#include <limits>

#include "replay/bit_stream.h"

namespace vsss::replay::detail {

namespace {

// An item: u8 kind, varint zigzag(frame - the first item's frame), varint blob length, the blob.
// The first item's frame is written against 0, the others against the first item's.
void put_varint(std::string& out, std::uint64_t v) {
  for (; v >= 0x80; v >>= 7) out.push_back(static_cast<char>((v & 0x7f) | 0x80));
  out.push_back(static_cast<char>(v));
}

std::uint64_t get_varint(std::string_view data, std::size_t& pos) {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (pos >= data.size()) throw DecodeError("chunk item cut short");
    const auto byte = static_cast<std::uint8_t>(data[pos++]);
    v |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
    if (!(byte & 0x80)) return v;
  }
  throw DecodeError("chunk item has a bad number");
}

}  // namespace

void ChunkBuilder::add(ChunkItemKind kind, std::int64_t frame, std::string_view blob) {
  if (items_ == 0) base_ = first_ = last_ = frame;
  raw_.push_back(static_cast<char>(kind));
  // Wraps instead of overflowing for absurd frame numbers; the reader undoes it the same way.
  put_varint(
      raw_, zigzag(static_cast<std::int64_t>(static_cast<std::uint64_t>(frame) -
                                             static_cast<std::uint64_t>(items_ == 0 ? 0 : base_))));
  put_varint(raw_, blob.size());
  raw_.append(blob);
  ++items_;
  first_ = std::min(first_, frame);
  last_ = std::max(last_, frame);
}

StoredChunk ChunkBuilder::compress(std::int64_t number, int zstd_level) const {
  StoredChunk c;
  c.first_frame = first_;
  c.last_frame = last_;
  c.items = items_;
  c.raw_bytes = static_cast<std::int64_t>(raw_.size());
  c.data.resize(ZSTD_compressBound(raw_.size()));
  const std::size_t n =
      ZSTD_compress(c.data.data(), c.data.size(), raw_.data(), raw_.size(), zstd_level);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  c.data.resize(n);
  c.xxh64 = chunk_checksum(number, c.data);
  return c;
}

StoredChunk ChunkBuilder::finish(std::int64_t number, int zstd_level) {
  StoredChunk c = compress(number, zstd_level);
  raw_.clear();
  items_ = 0;
  return c;
}

std::uint64_t chunk_checksum(std::int64_t number, std::string_view data) {
  // Seeded with the chunk's number, so that a chunk copied over another's row does not pass.
  return XXH64(data.data(), data.size(), static_cast<XXH64_hash_t>(number));
}

std::vector<ChunkItem> open_chunk(std::int64_t number, std::int64_t codec, std::uint64_t xxh64,
                                  std::int64_t raw_bytes, std::string_view data, std::string& raw,
                                  std::int64_t max_raw_bytes) {
  if (chunk_checksum(number, data) != xxh64) throw DecodeError("checksum mismatch");
  if (codec != kChunkCodecBitBlobs) throw DecodeError("unknown codec " + std::to_string(codec));
  if (raw_bytes < 0 || raw_bytes > max_raw_bytes) throw DecodeError("bad decompressed size");
  const unsigned long long content = ZSTD_getFrameContentSize(data.data(), data.size());
  if (content != static_cast<unsigned long long>(raw_bytes))
    throw DecodeError("decompressed size does not match");
  raw.resize(static_cast<std::size_t>(raw_bytes));
  const std::size_t n = ZSTD_decompress(raw.data(), raw.size(), data.data(), data.size());
  if (ZSTD_isError(n) || n != raw.size()) throw DecodeError("does not decompress");
  return split_chunk(raw);
}

std::vector<ChunkItem> split_chunk(std::string_view all) {
  std::vector<ChunkItem> items;
  std::size_t pos = 0;
  std::int64_t first = 0;
  while (pos < all.size()) {
    const auto kind = static_cast<std::uint8_t>(all[pos++]);
    if (kind > static_cast<std::uint8_t>(ChunkItemKind::YellowTick))
      throw DecodeError("bad chunk item kind");
    const std::int64_t offset = unzigzag(get_varint(all, pos));
    const std::int64_t frame = static_cast<std::int64_t>(
        static_cast<std::uint64_t>(items.empty() ? 0 : first) + static_cast<std::uint64_t>(offset));
    if (items.empty()) first = frame;
    const std::uint64_t size = get_varint(all, pos);
    if (size > all.size() - pos) throw DecodeError("chunk item longer than the chunk");
    items.push_back({static_cast<ChunkItemKind>(kind), frame, all.substr(pos, size)});
    pos += size;
  }
  return items;
}

}  // namespace vsss::replay::detail
