#include "subtask/recording/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "mcap_format.hpp"

namespace subtask::recording {

using mcap::Out;

namespace {

Out schema_content(const McapSchema& s) {
  Out o;
  o.put(s.id);
  o.string(s.name);
  o.string(s.encoding);
  o.string(s.data);  // bytes: u32 length + data, as a string
  return o;
}

Out channel_content(const McapChannel& c) {
  Out o;
  o.put(c.id);
  o.put(c.schema_id);
  o.string(c.topic);
  o.string(c.message_encoding);
  Out map;
  for (const auto& [k, v] : c.metadata) {
    map.string(k);
    map.string(v);
  }
  o.put<std::uint32_t>(static_cast<std::uint32_t>(map.bytes.size()));
  o.raw(map.bytes.data(), map.bytes.size());
  return o;
}

}  // namespace

McapWriter::McapWriter(const std::string& path, std::size_t chunk_bytes)
    : path_(path), chunk_bytes_(chunk_bytes) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  Out magic;
  magic.raw(mcap::kMagic, sizeof mcap::kMagic);
  emit(magic.bytes);
  Out header;
  header.string("");         // profile: none (plain CDR and OMG IDL)
  header.string("subtask");  // library
  emit(Out::record(mcap::kHeader, header));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const std::exception&) {  // a destructor must not throw; close() reported nothing
  }
}

void McapWriter::emit(const std::vector<std::uint8_t>& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error(path_ + ": write failed (" + std::strerror(errno) + ")");
  }
  data_crc_ = mcap::crc32(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  McapSchema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  emit(Out::record(mcap::kSchema, schema_content(s)));
  schemas_.push_back(s);
  return s.id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& encoding,
                                      const std::map<std::string, std::string>& metadata) {
  McapChannel c{static_cast<std::uint16_t>(channels_.size()), schema_id, topic, encoding, metadata};
  emit(Out::record(mcap::kChannel, channel_content(c)));
  channels_.push_back(c);
  return c.id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                       const std::uint8_t* data, std::size_t size) {
  if (chunk_.empty()) {
    chunk_start_ = log_time;
    chunk_end_ = log_time;
  }
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  Out m;
  m.put(channel_id);
  m.put(sequence_[channel_id]++);
  m.put(log_time);
  m.put(publish_time);
  m.raw(data, size);
  const std::vector<std::uint8_t> rec = Out::record(mcap::kMessage, m);
  chunk_.insert(chunk_.end(), rec.begin(), rec.end());
  ++channel_counts_[channel_id];
  if (message_count_ == 0) start_time_ = end_time_ = log_time;
  start_time_ = std::min(start_time_, log_time);
  end_time_ = std::max(end_time_, log_time);
  ++message_count_;
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (!file_ || chunk_.empty()) return;
  Out c;
  c.put(chunk_start_);
  c.put(chunk_end_);
  c.put<std::uint64_t>(chunk_.size());  // uncompressed size
  c.put(mcap::crc32(0, chunk_.data(), chunk_.size()));
  c.string("");                          // no compression
  c.put<std::uint64_t>(chunk_.size());
  c.raw(chunk_.data(), chunk_.size());
  ChunkIndex index{chunk_start_, chunk_end_, offset_, 0, {}, 0, chunk_.size()};
  emit(Out::record(mcap::kChunk, c));
  index.length = offset_ - index.offset;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Out mi;
    mi.put(channel);
    mi.put<std::uint32_t>(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) {
      mi.put(time);
      mi.put(at);
    }
    index.index_offsets[channel] = offset_;
    emit(Out::record(mcap::kMessageIndex, mi));
  }
  index.index_length = offset_ - indexes_start;
  chunks_.push_back(index);
  chunk_.clear();
  chunk_index_.clear();
  if (std::fflush(file_) != 0) throw std::runtime_error(path_ + ": flush failed");
}

void McapWriter::close() {
  if (!file_) return;
  flush_chunk();
  Out data_end;
  data_end.put(data_crc_);
  emit(Out::record(mcap::kDataEnd, data_end));

  // Summary: groups of records, then one summary offset per group.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  std::vector<std::vector<std::uint8_t>> offsets;
  const auto group = [&](std::uint8_t op, const std::vector<Out>& contents) {
    if (contents.empty()) return;
    const std::uint64_t start = offset_;
    for (const Out& o : contents) {
      const auto rec = Out::record(op, o);
      summary_crc = mcap::crc32(summary_crc, rec.data(), rec.size());
      emit(rec);
    }
    Out so;
    so.put(op);
    so.put(start);
    so.put<std::uint64_t>(offset_ - start);
    offsets.push_back(Out::record(mcap::kSummaryOffset, so));
  };
  std::vector<Out> schemas, channels, stats(1), chunk_indexes;
  for (const auto& s : schemas_) schemas.push_back(schema_content(s));
  for (const auto& c : channels_) channels.push_back(channel_content(c));
  Out& st = stats.front();
  st.put(message_count_);
  st.put<std::uint16_t>(static_cast<std::uint16_t>(schemas_.size()));
  st.put<std::uint32_t>(static_cast<std::uint32_t>(channels_.size()));
  st.put<std::uint32_t>(0);  // attachments
  st.put<std::uint32_t>(0);  // metadata
  st.put<std::uint32_t>(static_cast<std::uint32_t>(chunks_.size()));
  st.put(start_time_);
  st.put(end_time_);
  st.put<std::uint32_t>(static_cast<std::uint32_t>(channel_counts_.size() * 10));
  for (const auto& [channel, count] : channel_counts_) {
    st.put(channel);
    st.put(count);
  }
  for (const ChunkIndex& ci : chunks_) {
    Out o;
    o.put(ci.start_time);
    o.put(ci.end_time);
    o.put(ci.offset);
    o.put(ci.length);
    o.put<std::uint32_t>(static_cast<std::uint32_t>(ci.index_offsets.size() * 10));
    for (const auto& [channel, at] : ci.index_offsets) {
      o.put(channel);
      o.put(at);
    }
    o.put(ci.index_length);
    o.string("");
    o.put(ci.size);  // compressed size = uncompressed size
    o.put(ci.size);
    chunk_indexes.push_back(o);
  }
  group(mcap::kSchema, schemas);
  group(mcap::kChannel, channels);
  group(mcap::kStatistics, stats);
  group(mcap::kChunkIndex, chunk_indexes);
  const std::uint64_t summary_offset_start = offset_;
  for (const auto& rec : offsets) {
    summary_crc = mcap::crc32(summary_crc, rec.data(), rec.size());
    emit(rec);
  }
  // The footer's CRC covers the summary through its own summary_offset_start field.
  Out footer_head;
  footer_head.put(mcap::kFooter);
  footer_head.put<std::uint64_t>(20);
  footer_head.put(summary_start);
  footer_head.put(summary_offset_start);
  summary_crc = mcap::crc32(summary_crc, footer_head.bytes.data(), footer_head.bytes.size());
  Out footer;
  footer.put(summary_start);
  footer.put(summary_offset_start);
  footer.put(summary_crc);
  emit(Out::record(mcap::kFooter, footer));
  Out magic;
  magic.raw(mcap::kMagic, sizeof mcap::kMagic);
  emit(magic.bytes);
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error(path_ + ": close failed");
}

}  // namespace subtask::recording
