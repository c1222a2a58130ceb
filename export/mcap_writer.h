// A writer of MCAP files (https://mcap.dev/spec, version 0): the header, schema and channel
// records, messages in zstd-compressed chunks followed by their message indexes, then the summary
// (schemas, channels, statistics, chunk indexes), the summary offsets and the footer, with every
// CRC the specification defines (data section, summary, each chunk's records). No Debian package
// writes MCAP, so the records are laid out here; zstd (libzstd) compresses and zlib's crc32
// computes the IEEE CRC-32 that MCAP specifies.
// Messages must come in non-decreasing log time (the chunk indexes' time ranges and the message
// indexes rely on it: an indexed reader then reads a time window chunk by chunk).
#pragma once
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <future>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vsss::mcap {

// The MCAP magic, at the start and at the end of the file.
inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};

// Record opcodes (mcap.dev/spec, "Records").
enum class Opcode : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Statistics = 0x0B,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

// The bound: a chunk's records take at most this many bytes before compression, so an
// indexed reader never inflates more than 4 MiB to reach one message.
inline constexpr std::size_t kMaxChunkBytes = 4u << 20;

struct McapWriterOptions {
  std::string profile;  // the header's profile: "" (none of the well-known ones applies)
  std::string library = "vsss";
  // A chunk is closed before a message that would take its records past this size. A message
  // bigger than the bound on its own gets a chunk of its own (the only way to store it).
  std::size_t chunk_bytes_max = kMaxChunkBytes;
  int zstd_level = 3;  // zstd's default: fast, and most of the gain on repetitive JSON
};

struct McapStatistics {
  std::uint64_t message_count = 0;
  std::uint64_t chunk_count = 0;
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
  std::uint64_t file_bytes = 0;          // after finish()
  std::uint64_t uncompressed_bytes = 0;  // of every chunk's records
  std::size_t largest_chunk_bytes = 0;   // uncompressed
};

class McapWriter {
 public:
  // Opens `path` for writing (truncated) and writes the magic and the header. Throws
  // std::runtime_error naming the path when it cannot be written.
  McapWriter(const std::string& path, McapWriterOptions options = {});
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Ids are given from 1 (0 is MCAP's "no schema"). Each record goes into the current chunk, so a
  // streaming reader meets it before any message that uses it, and again into the summary.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           std::string_view data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});

  // Throws std::logic_error on an unknown channel or a log time earlier than the last message's.
  void write_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                     std::uint64_t publish_time_ns, std::string_view data);

  // Closes the last chunk, writes the data end, the summary, the summary offsets, the footer and
  // the closing magic, and closes the file. Throws std::runtime_error when writing failed. At
  // most once; the destructor does not finish (a file left unfinished has no footer).
  const McapStatistics& finish();
  const McapStatistics& statistics() const { return stats_; }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start_ns = 0, end_ns = 0;
    std::uint64_t chunk_offset = 0, chunk_length = 0;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length = 0;
    std::uint64_t compressed_size = 0, uncompressed_size = 0;
  };
  struct Channel {
    std::uint16_t schema_id = 0;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
    std::uint32_t next_sequence = 0;
  };
  struct Schema {
    std::string name, encoding, data;
  };

  void put(std::string_view bytes);  // to the file, counted into the data section's CRC
  // Closes the open chunk: its records are compressed on a thread of their own while the next
  // chunk fills (zstd and the CRC were a sixth of the export's time), and written, with its
  // message indexes, at the next flush or at finish(): the file's order is the chunks' order.
  void flush_chunk();
  void write_pending_chunk();
  void add_to_chunk(const std::string& record);  // a schema or channel record

  McapWriterOptions options_;
  std::ofstream file_;
  std::string path_;
  std::uint64_t offset_ = 0;    // bytes written so far
  std::uint32_t data_crc_ = 0;  // of everything before the data end record
  bool finished_ = false;

  std::vector<Schema> schemas_;    // id = index + 1
  std::vector<Channel> channels_;  // id = index + 1

  // The open chunk: its records, and per channel (log time, offset in the records) pairs.
  std::string chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  bool chunk_has_messages_ = false;
  // A closed chunk being compressed: what it needs to be written once that is done.
  struct Compressed {
    std::string bytes;
    std::uint32_t records_crc = 0;  // of the uncompressed records, as the chunk record holds
  };
  struct PendingChunk {
    std::future<Compressed> compressed;
    std::uint64_t start_ns = 0, end_ns = 0, records_size = 0;
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
  };
  std::optional<PendingChunk> pending_;

  std::uint64_t last_log_time_ns_ = 0;
  std::vector<ChunkIndexEntry> chunk_indexes_;
  McapStatistics stats_;
};

// The IEEE CRC-32 (zlib's crc32) of `bytes`, continuing `crc` (0 to start): what MCAP's CRC
// fields hold.
std::uint32_t crc32_of(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace vsss::mcap
