// Writes MCAP files (https://mcap.dev/spec): uncompressed chunks, each followed by its message
// indexes, attachments and metadata between them, then a summary section (schemas, channels,
// statistics, chunk, attachment and metadata indexes, summary offsets) and the footer. Every
// finished chunk is on disk as soon as it is written, so a file cut short by a crash keeps all
// its completed chunks (see McapReader's recover mode). Room for the summary stays allocated
// past the end of the file, so a full disk is met one chunk early: that chunk is cut off again
// and the file finished at once; later messages are dropped (counted).
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace subtask::recording {

struct McapSchema {
  std::uint16_t id = 0;
  std::string name;      // e.g. "subtask::msg::JointState"
  std::string encoding;  // e.g. "omgidl"
  std::string data;      // e.g. the IDL text
};
bool operator==(const McapSchema& a, const McapSchema& b);

struct McapChannel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;
};
bool operator==(const McapChannel& a, const McapChannel& b);

// A file kept in the recording (an MCAP attachment), e.g. the robot's URDF.
struct McapAttachment {
  std::string name;        // e.g. "robot.urdf"
  std::string media_type;  // e.g. "application/xml"
  std::string data;
  std::uint64_t log_time = 0, create_time = 0;  // [ns]
};

// Named key-value pairs (an MCAP metadata record), e.g. the robot's chain.
struct McapMetadata {
  std::string name;
  std::map<std::string, std::string> entries;
};

class McapWriter {
 public:
  // Creates `path` and writes the magic and header; throws std::runtime_error on I/O errors.
  McapWriter(const std::string& path, std::size_t chunk_bytes = 1 << 20);
  ~McapWriter();  // close()s if still open
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // Written at once, between chunks (the open chunk first), and indexed in the summary.
  void add_attachment(const McapAttachment& attachment);
  void add_metadata(const McapMetadata& metadata);
  // Times in ns. The message joins the open chunk, which is written once it holds chunk_bytes.
  void write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
             const std::uint8_t* data, std::size_t size);
  // Writes the open chunk and its message indexes, and flushes them to the OS. Throws
  // std::runtime_error (and error() tells it from then on) if they cannot be written, after
  // finishing the file without them.
  void flush_chunk();
  // Finishes the file: last chunk, data end, summary, footer, magic. Throws if the summary
  // cannot be written; the file then ends after its last complete chunk.
  void close();

  // The first write error ("" if none): from then on messages are dropped.
  const std::string& error() const { return error_; }
  std::uint64_t dropped() const { return dropped_; }  // messages not written because of it

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    std::uint64_t index_length, size;
  };

  struct AttachmentIndex {
    std::uint64_t offset, length, log_time, create_time, data_size;
    std::string name, media_type;
  };
  struct MetadataIndex {
    std::uint64_t offset, length;
    std::string name;
  };

  void emit(const std::vector<std::uint8_t>& bytes);  // to the file, counted in the data CRC
  void write_chunk();
  void write_summary();
  std::uint64_t count_messages() const;  // in the open chunk
  // Allocates room past the end of the file for a summary of `chunks` chunks; throws if the
  // disk is full.
  void reserve_summary(std::size_t chunks);
  // Cuts the file back to `offset` (the end of the last complete record), whose data CRC was `crc`.
  void roll_back(std::uint64_t offset, std::uint32_t crc);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::size_t chunk_bytes_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::vector<McapSchema> schemas_;
  std::vector<McapChannel> channels_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  // The open chunk.
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::vector<ChunkIndex> chunks_;
  std::vector<AttachmentIndex> attachments_;
  std::vector<MetadataIndex> metadata_;
  std::uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;  // of the chunks on disk
  std::string error_;
  std::uint64_t dropped_ = 0;
};

}  // namespace subtask::recording
