// Fuzz target: a format 2 chunk through the reader's chunk parser (replay/log_chunk.h), as
// MatchLogReader opens a chunks row. The checksum would stop almost every mutated input before
// the parsers, so the target computes it over the input, as a writer would have. The input is
//
//   byte 0       even: the rest is a decompressed chunk, split into its items (split_chunk);
//                odd: bytes 1 to 4 are the row's raw_bytes (little-endian), the rest its zstd
//                data, checksummed, decompressed and split (open_chunk)
//
// Damage is a DecodeError, the reader's documented path; anything else escaping is a finding.
// What an opened chunk must do: written again item by item (ChunkBuilder, as the writer does),
// it opens to the very same items.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/fuzz_check.h"
#include "replay/bit_stream.h"
#include "replay/log_chunk.h"

namespace {

namespace detail = vsss::replay::detail;

// Well beyond any chunk, small enough that a claimed size never exhausts the fuzzer's memory.
constexpr std::int64_t kMaxRawBytes = std::int64_t{1} << 24;

void check_written_again(const std::vector<detail::ChunkItem>& items) {
  detail::ChunkBuilder builder;
  for (const auto& item : items) builder.add(item.kind, item.frame, item.blob);
  if (items.empty()) {
    vsss::fuzz::require(builder.empty(), "no items make an empty chunk");
    return;
  }
  const detail::StoredChunk stored = builder.finish(7, 1);
  std::string raw;
  const auto again = detail::open_chunk(7, stored.codec, stored.xxh64, stored.raw_bytes,
                                        stored.data, raw, kMaxRawBytes);
  vsss::fuzz::require(again.size() == items.size(), "a chunk written again has its items");
  for (std::size_t i = 0; i < items.size(); ++i)
    vsss::fuzz::require(again[i].kind == items[i].kind && again[i].frame == items[i].frame &&
                            again[i].blob == items[i].blob,
                        "a chunk written again has the same items");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view in(reinterpret_cast<const char*>(data), size);
  if (in.empty()) return 0;
  const bool compressed = in.front() % 2 == 1;
  in.remove_prefix(1);
  std::vector<detail::ChunkItem> items;
  std::string raw;
  try {
    if (!compressed) {
      items = detail::split_chunk(in);
    } else {
      std::int64_t raw_bytes = 0;
      for (int i = 0; i < 4 && !in.empty(); ++i) {
        raw_bytes |= static_cast<std::int64_t>(static_cast<std::uint8_t>(in.front())) << (8 * i);
        in.remove_prefix(1);
      }
      items = detail::open_chunk(3, detail::kChunkCodecBitBlobs, detail::chunk_checksum(3, in),
                                 raw_bytes, in, raw, kMaxRawBytes);
    }
  } catch (const detail::DecodeError&) {
    return 0;
  }
  for (const auto& item : items)
    vsss::fuzz::require(item.kind <= detail::ChunkItemKind::YellowTick, "an item of a known kind");
  check_written_again(items);
  return 0;
}
