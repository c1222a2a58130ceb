#include "export/mcap_writer.h"

#include <zlib.h>
#include <zstd.h>

#include <limits>
#include <stdexcept>

namespace vsss::mcap {

namespace {

// MCAP is little-endian throughout; the bytes are put one by one so that the layout does not
// depend on the machine's.
void put_u8(std::string& out, std::uint8_t v) {
  out.push_back(static_cast<char>(v));
}
void put_u16(std::string& out, std::uint16_t v) {
  for (int i = 0; i < 2; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
std::uint32_t checked_u32(std::size_t n, const char* what) {
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error(std::string("MCAP: ") + what + " longer than 4 GiB");
  return static_cast<std::uint32_t>(n);
}
// String and Bytes fields: a uint32 length, then the bytes.
void put_str(std::string& out, std::string_view s) {
  put_u32(out, checked_u32(s.size(), "a string"));
  out.append(s);
}
void put_map(std::string& out, const std::map<std::string, std::string>& m) {
  std::string body;
  for (const auto& [k, v] : m) {
    put_str(body, k);
    put_str(body, v);
  }
  put_str(out, body);
}
// A record: opcode, uint64 length of the content, content.
void put_record(std::string& out, Opcode op, std::string_view content) {
  put_u8(out, static_cast<std::uint8_t>(op));
  put_u64(out, content.size());
  out.append(content);
}

std::string schema_record(std::uint16_t id, const std::string& name, const std::string& encoding,
                          std::string_view data) {
  std::string c;
  put_u16(c, id);
  put_str(c, name);
  put_str(c, encoding);
  put_str(c, data);
  std::string r;
  put_record(r, Opcode::Schema, c);
  return r;
}

std::string channel_record(std::uint16_t id, std::uint16_t schema_id, const std::string& topic,
                           const std::string& encoding,
                           const std::map<std::string, std::string>& metadata) {
  std::string c;
  put_u16(c, id);
  put_u16(c, schema_id);
  put_str(c, topic);
  put_str(c, encoding);
  put_map(c, metadata);
  std::string r;
  put_record(r, Opcode::Channel, c);
  return r;
}

}  // namespace

std::uint32_t crc32_of(std::string_view bytes, std::uint32_t crc) {
  // zlib's crc32 takes a uInt length: feed it in pieces that fit.
  uLong c = crc;
  const auto* p = reinterpret_cast<const Bytef*>(bytes.data());
  std::size_t left = bytes.size();
  while (left > 0) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
    c = ::crc32(c, p, n);
    p += n;
    left -= n;
  }
  return static_cast<std::uint32_t>(c);
}

McapWriter::McapWriter(const std::string& path, McapWriterOptions options)
    : options_(std::move(options)), path_(path) {
  if (options_.chunk_bytes_max == 0) throw std::invalid_argument("MCAP: a chunk bound of 0 bytes");
  file_.open(path, std::ios::binary | std::ios::trunc);
  if (!file_) throw std::runtime_error("cannot write " + path);
  put(kMagic);
  std::string c;
  put_str(c, options_.profile);
  put_str(c, options_.library);
  std::string r;
  put_record(r, Opcode::Header, c);
  put(r);
}

McapWriter::~McapWriter() = default;

void McapWriter::put(std::string_view bytes) {
  file_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  data_crc_ = crc32_of(bytes, data_crc_);
  offset_ += bytes.size();
}

void McapWriter::add_to_chunk(const std::string& record) {
  // A schema or channel made in the middle of a chunk obeys the chunk's bound like a message.
  if (chunk_has_messages_ && chunk_.size() + record.size() > options_.chunk_bytes_max)
    flush_chunk();
  chunk_ += record;
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     std::string_view data) {
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max())
    throw std::length_error("MCAP: too many schemas");
  schemas_.push_back({name, encoding, std::string(data)});
  const auto id = static_cast<std::uint16_t>(schemas_.size());
  add_to_chunk(schema_record(id, name, encoding, data));
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) throw std::logic_error("MCAP: unknown schema id");
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max())
    throw std::length_error("MCAP: too many channels");
  channels_.push_back({schema_id, topic, message_encoding, metadata, 0});
  const auto id = static_cast<std::uint16_t>(channels_.size());
  add_to_chunk(channel_record(id, schema_id, topic, message_encoding, metadata));
  return id;
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint64_t log_time_ns,
                               std::uint64_t publish_time_ns, std::string_view data) {
  if (finished_) throw std::logic_error("MCAP: message after finish()");
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::logic_error("MCAP: unknown channel id");
  if (stats_.message_count > 0 && log_time_ns < last_log_time_ns_)
    throw std::logic_error("MCAP: log time earlier than the previous message's");
  // 1 opcode + 8 length + 2 channel + 4 sequence + 8 + 8 times.
  constexpr std::size_t kMessageHeaderBytes = 31;
  if (chunk_has_messages_ &&
      chunk_.size() + kMessageHeaderBytes + data.size() > options_.chunk_bytes_max)
    flush_chunk();
  Channel& channel = channels_[channel_id - 1];
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  put_u8(chunk_, static_cast<std::uint8_t>(Opcode::Message));
  put_u64(chunk_, kMessageHeaderBytes - 9 + data.size());
  put_u16(chunk_, channel_id);
  put_u32(chunk_, channel.next_sequence++);
  put_u64(chunk_, log_time_ns);
  put_u64(chunk_, publish_time_ns);
  chunk_.append(data);
  if (!chunk_has_messages_) chunk_start_ns_ = log_time_ns;
  chunk_end_ns_ = log_time_ns;
  chunk_has_messages_ = true;

  if (stats_.message_count == 0) stats_.message_start_time_ns = log_time_ns;
  stats_.message_end_time_ns = log_time_ns;
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  last_log_time_ns_ = log_time_ns;
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  write_pending_chunk();
  PendingChunk p;
  p.start_ns = chunk_has_messages_ ? chunk_start_ns_ : 0;
  p.end_ns = chunk_has_messages_ ? chunk_end_ns_ : 0;
  p.records_size = chunk_.size();
  p.index = std::move(chunk_index_);
  p.compressed =
      std::async(std::launch::async, [records = std::move(chunk_), level = options_.zstd_level] {
        Compressed c;
        c.bytes.resize(ZSTD_compressBound(records.size()));
        const std::size_t n =
            ZSTD_compress(c.bytes.data(), c.bytes.size(), records.data(), records.size(), level);
        if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
        c.bytes.resize(n);
        c.records_crc = crc32_of(records);
        return c;
      });
  pending_ = std::move(p);
  chunk_.clear();
  // The records went with the compression: room for the next chunk at once, not grown by
  // doubling (a copy of everything at each step).
  chunk_.reserve(options_.chunk_bytes_max);
  chunk_index_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::write_pending_chunk() {
  if (!pending_) return;
  PendingChunk p = std::move(*pending_);
  pending_.reset();
  const Compressed compressed = p.compressed.get();

  ChunkIndexEntry entry;
  entry.start_ns = p.start_ns;
  entry.end_ns = p.end_ns;
  entry.chunk_offset = offset_;
  entry.compressed_size = compressed.bytes.size();
  entry.uncompressed_size = p.records_size;

  std::string c;
  put_u64(c, entry.start_ns);
  put_u64(c, entry.end_ns);
  put_u64(c, p.records_size);
  put_u32(c, compressed.records_crc);
  put_str(c, "zstd");
  put_u64(c, compressed.bytes.size());
  c += compressed.bytes;
  std::string record;
  put_record(record, Opcode::Chunk, c);
  put(record);
  entry.chunk_length = record.size();

  // One message index per channel with messages in the chunk, right after it.
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : p.index) {
    std::string ic;
    put_u16(ic, channel);
    put_u32(ic, checked_u32(entries.size() * 16, "a message index"));
    for (const auto& [time, offset] : entries) {
      put_u64(ic, time);
      put_u64(ic, offset);
    }
    entry.message_index_offsets[channel] = offset_;
    std::string ir;
    put_record(ir, Opcode::MessageIndex, ic);
    put(ir);
  }
  entry.message_index_length = offset_ - indexes_start;

  stats_.uncompressed_bytes += p.records_size;
  stats_.largest_chunk_bytes =
      std::max(stats_.largest_chunk_bytes, static_cast<std::size_t>(p.records_size));
  ++stats_.chunk_count;
  chunk_indexes_.push_back(std::move(entry));
}

const McapStatistics& McapWriter::finish() {
  if (finished_) throw std::logic_error("MCAP: finish() twice");
  finished_ = true;
  flush_chunk();
  write_pending_chunk();

  std::string data_end;
  {
    std::string c;
    put_u32(c, data_crc_);
    put_record(data_end, Opcode::DataEnd, c);
  }
  put(data_end);

  // The summary: each group of records, with the offset and length of each for the summary
  // offsets that follow it.
  const std::uint64_t summary_start = offset_;
  std::string summary;
  struct Group {
    Opcode op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, const std::string& records) {
    if (records.empty()) return;
    groups.push_back({op, summary_start + summary.size(), records.size()});
    summary += records;
  };
  std::string records;
  for (std::size_t i = 0; i < schemas_.size(); ++i)
    records += schema_record(static_cast<std::uint16_t>(i + 1), schemas_[i].name,
                             schemas_[i].encoding, schemas_[i].data);
  group(Opcode::Schema, records);
  records.clear();
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const Channel& ch = channels_[i];
    records += channel_record(static_cast<std::uint16_t>(i + 1), ch.schema_id, ch.topic,
                              ch.encoding, ch.metadata);
  }
  group(Opcode::Channel, records);
  records.clear();
  {
    std::string c;
    put_u64(c, stats_.message_count);
    put_u16(c, static_cast<std::uint16_t>(schemas_.size()));
    put_u32(c, static_cast<std::uint32_t>(channels_.size()));
    put_u32(c, 0);  // attachments
    put_u32(c, 0);  // metadata records
    put_u32(c, static_cast<std::uint32_t>(stats_.chunk_count));
    put_u64(c, stats_.message_start_time_ns);
    put_u64(c, stats_.message_end_time_ns);
    std::string counts;
    for (const auto& [channel, count] : stats_.channel_message_counts) {
      put_u16(counts, channel);
      put_u64(counts, count);
    }
    put_str(c, counts);
    put_record(records, Opcode::Statistics, c);
  }
  group(Opcode::Statistics, records);
  records.clear();
  for (const ChunkIndexEntry& e : chunk_indexes_) {
    std::string c;
    put_u64(c, e.start_ns);
    put_u64(c, e.end_ns);
    put_u64(c, e.chunk_offset);
    put_u64(c, e.chunk_length);
    std::string offsets;
    for (const auto& [channel, offset] : e.message_index_offsets) {
      put_u16(offsets, channel);
      put_u64(offsets, offset);
    }
    put_str(c, offsets);
    put_u64(c, e.message_index_length);
    put_str(c, "zstd");
    put_u64(c, e.compressed_size);
    put_u64(c, e.uncompressed_size);
    put_record(records, Opcode::ChunkIndex, c);
  }
  group(Opcode::ChunkIndex, records);

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    std::string c;
    put_u8(c, static_cast<std::uint8_t>(g.op));
    put_u64(c, g.start);
    put_u64(c, g.length);
    put_record(summary, Opcode::SummaryOffset, c);
  }

  // The footer's CRC covers the summary, the summary offsets and the footer up to the CRC field.
  std::string footer;
  put_u8(footer, static_cast<std::uint8_t>(Opcode::Footer));
  put_u64(footer, 8 + 8 + 4);
  put_u64(footer, summary_start);
  put_u64(footer, summary_offset_start);
  std::uint32_t crc = crc32_of(summary);
  crc = crc32_of(footer, crc);
  put_u32(footer, crc);
  put(summary);
  put(footer);
  put(kMagic);
  file_.close();
  if (!file_) throw std::runtime_error("writing " + path_ + " failed");
  stats_.file_bytes = offset_;
  return stats_;
}

}  // namespace vsss::mcap
