#include "subtask/recording/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>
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
  o.map(c.metadata);
  return o;
}

Out metadata_content(const McapMetadata& m) {
  Out o;
  o.string(m.name);
  o.map(m.entries);
  return o;
}

}  // namespace

bool operator==(const McapSchema& a, const McapSchema& b) {
  return a.id == b.id && a.name == b.name && a.encoding == b.encoding && a.data == b.data;
}

bool operator==(const McapChannel& a, const McapChannel& b) {
  return a.id == b.id && a.schema_id == b.schema_id && a.topic == b.topic && a.message_encoding == b.message_encoding &&
         a.metadata == b.metadata;
}

McapWriter::McapWriter(const std::string& path, std::size_t chunk_bytes)
    : path_(path), chunk_bytes_(chunk_bytes) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  // Unbuffered: a failed write is seen at once, and roll_back() knows what is on disk. Chunks
  // are written whole, so this costs no extra system calls where it matters.
  std::setvbuf(file_, nullptr, _IONBF, 0);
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

void McapWriter::add_attachment(const McapAttachment& a) {
  if (!error_.empty()) return;
  if (!chunk_.empty()) flush_chunk();
  Out o;
  o.put(a.log_time);
  o.put(a.create_time);
  o.string(a.name);
  o.string(a.media_type);
  o.put<std::uint64_t>(a.data.size());
  o.raw(a.data.data(), a.data.size());
  o.put(mcap::crc32(0, o.bytes.data(), o.bytes.size()));
  const std::uint64_t at = offset_;
  emit(Out::record(mcap::kAttachment, o));
  attachments_.push_back({at, offset_ - at, a.log_time, a.create_time, a.data.size(), a.name, a.media_type});
}

void McapWriter::add_metadata(const McapMetadata& m) {
  if (!error_.empty()) return;
  if (!chunk_.empty()) flush_chunk();
  const std::uint64_t at = offset_;
  emit(Out::record(mcap::kMetadata, metadata_content(m)));
  metadata_.push_back({at, offset_ - at, m.name});
}

void McapWriter::reserve_summary(std::size_t chunks) {
  std::uint64_t bytes = 4096 + 64 * chunks * (1 + channels_.size());
  for (const McapSchema& schema : schemas_) bytes += 64 + schema.name.size() + schema.data.size();
  for (const McapChannel& channel : channels_) bytes += 256 + channel.topic.size();
  for (const AttachmentIndex& a : attachments_) bytes += 128 + a.name.size() + a.media_type.size();
  for (const MetadataIndex& m : metadata_) bytes += 64 + m.name.size();
  // Blocks past the end of the file, so that the summary fits when the disk fills up.
  const int r = ::fallocate(fileno(file_), FALLOC_FL_KEEP_SIZE, static_cast<off_t>(offset_), static_cast<off_t>(bytes));
  if (r != 0 && errno == ENOSPC) throw std::runtime_error(path_ + ": write failed (" + std::strerror(errno) + ")");
}  // other errors: a file system without fallocate() gets no reservation

void McapWriter::roll_back(std::uint64_t offset, std::uint32_t crc) {
  if (::ftruncate(fileno(file_), static_cast<off_t>(offset)) != 0 ||
      fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0) {
    throw std::runtime_error(path_ + ": could not cut the file back to its last complete chunk (" +
                             std::strerror(errno) + ")");
  }
  std::clearerr(file_);
  offset_ = offset;
  data_crc_ = crc;
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                       const std::uint8_t* data, std::size_t size) {
  if (!error_.empty()) {  // a chunk could not be written: nothing more is
    ++dropped_;
    return;
  }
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
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (!file_ || chunk_.empty()) return;
  const std::uint64_t start = offset_;
  const std::uint32_t crc = data_crc_;
  try {
    write_chunk();
  } catch (const std::runtime_error& e) {
    // The disk is full, or failing: the file ends after its last complete chunk again, this
    // chunk's messages are lost, and the file is finished at once, while the space the cut
    // chunk freed is there for its summary.
    dropped_ += count_messages();
    chunk_.clear();
    chunk_index_.clear();
    error_ = e.what();
    roll_back(start, crc);
    try {
      reserve_summary(chunks_.size());  // the cut gave back the blocks past its end
    } catch (const std::runtime_error&) {  // close() may still find room
    }
    close();
    throw;
  }
}

std::uint64_t McapWriter::count_messages() const {
  std::uint64_t n = 0;
  for (const auto& [channel, entries] : chunk_index_) n += entries.size();
  return n;
}

void McapWriter::write_chunk() {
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
  if (std::fflush(file_) != 0) throw std::runtime_error(path_ + ": flush failed (" + std::strerror(errno) + ")");
  reserve_summary(chunks_.size() + 1);
  // On disk: the chunk's messages count from now on.
  for (const auto& [channel, entries] : chunk_index_) channel_counts_[channel] += entries.size();
  if (message_count_ == 0) start_time_ = chunk_start_, end_time_ = chunk_end_;
  start_time_ = std::min(start_time_, chunk_start_);
  end_time_ = std::max(end_time_, chunk_end_);
  message_count_ += count_messages();
  chunks_.push_back(index);
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::close() {
  if (!file_) return;
  if (error_.empty()) {
    try {
      flush_chunk();  // closes the file itself if it fails
      if (!file_) return;
    } catch (const std::runtime_error&) {  // error() has it
      return;
    }
  }
  const std::uint64_t data_end_at = offset_;
  try {
    write_summary();
  } catch (const std::runtime_error& e) {
    roll_back(data_end_at, data_crc_);
    std::fclose(file_);
    file_ = nullptr;
    const std::string what = std::string(e.what()) + "; " + path_ +
                             " ends after its last complete chunk, without its summary (`subtask recover` reads it)";
    if (error_.empty()) error_ = what;
    throw std::runtime_error(what);
  }
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error(path_ + ": close failed");
}

void McapWriter::write_summary() {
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
  std::vector<Out> schemas, channels, stats(1), chunk_indexes, attachment_indexes, metadata_indexes;
  for (const auto& s : schemas_) schemas.push_back(schema_content(s));
  for (const auto& c : channels_) channels.push_back(channel_content(c));
  Out& st = stats.front();
  st.put(message_count_);
  st.put<std::uint16_t>(static_cast<std::uint16_t>(schemas_.size()));
  st.put<std::uint32_t>(static_cast<std::uint32_t>(channels_.size()));
  st.put<std::uint32_t>(static_cast<std::uint32_t>(attachments_.size()));
  st.put<std::uint32_t>(static_cast<std::uint32_t>(metadata_.size()));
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
  for (const AttachmentIndex& a : attachments_) {
    Out o;
    o.put(a.offset);
    o.put(a.length);
    o.put(a.log_time);
    o.put(a.create_time);
    o.put(a.data_size);
    o.string(a.name);
    o.string(a.media_type);
    attachment_indexes.push_back(o);
  }
  for (const MetadataIndex& m : metadata_) {
    Out o;
    o.put(m.offset);
    o.put(m.length);
    o.string(m.name);
    metadata_indexes.push_back(o);
  }
  group(mcap::kSchema, schemas);
  group(mcap::kChannel, channels);
  group(mcap::kStatistics, stats);
  group(mcap::kChunkIndex, chunk_indexes);
  group(mcap::kAttachmentIndex, attachment_indexes);
  group(mcap::kMetadataIndex, metadata_indexes);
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
}

}  // namespace subtask::recording
