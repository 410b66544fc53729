#include "subtask/recording/mcap_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "mcap_format.hpp"

namespace subtask::recording {
namespace {

// Bounds-checked little-endian reads; a short read throws Short.
struct Short {};

class In {
 public:
  In(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<std::uint64_t>(p_[i]) << (8 * i);
    p_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::string string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(p_), n);
    p_ += n;
    return s;
  }
  In sub(std::size_t n) {
    need(n);
    In s(p_, n);
    p_ += n;
    return s;
  }
  std::vector<std::uint8_t> rest() {
    std::vector<std::uint8_t> v(p_, end_);
    p_ = end_;
    return v;
  }
  bool empty() const { return p_ == end_; }
  const std::uint8_t* pos() const { return p_; }

 private:
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(end_ - p_) < n) throw Short{};
  }
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

McapSchema parse_schema(In in) {
  McapSchema s;
  s.id = in.get<std::uint16_t>();
  s.name = in.string();
  s.encoding = in.string();
  s.data = in.string();
  return s;
}

std::map<std::string, std::string> parse_map(In& in) {
  std::map<std::string, std::string> entries;
  In map = in.sub(in.get<std::uint32_t>());
  while (!map.empty()) {
    std::string k = map.string();
    entries[k] = map.string();
  }
  return entries;
}

McapChannel parse_channel(In in) {
  McapChannel c;
  c.id = in.get<std::uint16_t>();
  c.schema_id = in.get<std::uint16_t>();
  c.topic = in.string();
  c.message_encoding = in.string();
  c.metadata = parse_map(in);
  return c;
}

McapMetadata parse_metadata(In in) {
  McapMetadata m;
  m.name = in.string();
  m.entries = parse_map(in);
  return m;
}

// `crc_ok`: the record's CRC (of every field before it) matches, or is 0 (not computed).
McapAttachment parse_attachment(In in, bool& crc_ok) {
  const std::uint8_t* start = in.pos();
  McapAttachment a;
  a.log_time = in.get<std::uint64_t>();
  a.create_time = in.get<std::uint64_t>();
  a.name = in.string();
  a.media_type = in.string();
  const std::vector<std::uint8_t> data = in.sub(in.get<std::uint64_t>()).rest();
  a.data.assign(data.begin(), data.end());
  const auto covered = static_cast<std::size_t>(in.pos() - start);
  const auto crc = in.get<std::uint32_t>();
  crc_ok = crc == 0 || mcap::crc32(0, start, covered) == crc;
  return a;
}

McapMessage parse_message(In in) {
  McapMessage m;
  m.channel_id = in.get<std::uint16_t>();
  m.sequence = in.get<std::uint32_t>();
  m.log_time = in.get<std::uint64_t>();
  m.publish_time = in.get<std::uint64_t>();
  m.data = in.rest();
  return m;
}

class Parser {
 public:
  Parser(const std::string& path, ReadMode mode) : path_(path), mode_(mode) {}

  McapContents parse(const std::vector<std::uint8_t>& file) {
    if (file.size() < 8 || !std::equal(mcap::kMagic, mcap::kMagic + 8, file.begin())) {
      throw McapError(path_ + ": not an MCAP file (no MCAP magic at the start)");
    }
    In in(file.data() + 8, file.size() - 8);
    bool data_end = false, footer = false;
    std::uint64_t stats_messages = 0;
    bool have_stats = false;
    while (!in.empty()) {
      const std::size_t at = static_cast<std::size_t>(in.pos() - file.data());
      std::uint8_t op = 0;
      In body(nullptr, 0);
      try {
        op = in.get<std::uint8_t>();
        body = in.sub(in.get<std::uint64_t>());
      } catch (const Short&) {
        if (footer && file.size() - at == 8) break;  // the closing magic, checked below
        return truncated(at, "a record is cut short");
      }
      try {
        switch (op) {
          case mcap::kSchema: declare(out_.schemas, parse_schema(body), "schema", at); break;
          case mcap::kChannel: declare(out_.channels, parse_channel(body), "channel", at); break;
          case mcap::kMessage: add(parse_message(body)); break;
          case mcap::kAttachment: {
            bool crc_ok = false;
            McapAttachment a = parse_attachment(body, crc_ok);
            if (crc_ok) {
              out_.attachments.push_back(std::move(a));
            } else {
              damage(path_ + ": attachment '" + a.name + "' at byte " + std::to_string(at) + " fails its CRC");
            }
            break;
          }
          case mcap::kMetadata: out_.metadata.push_back(parse_metadata(body)); break;
          case mcap::kChunk: chunk(body, at); break;
          case mcap::kDataEnd: {
            // The data section's CRC covers every byte before this record, magic included.
            const auto crc = body.get<std::uint32_t>();
            if (crc != 0 && mcap::crc32(0, file.data(), at) != crc) {
              damage(path_ + ": the data section fails its CRC (the file is damaged)");
            }
            data_end = true;
            summary_start_ = static_cast<std::size_t>(in.pos() - file.data());
            break;
          }
          case mcap::kStatistics:
            stats_messages = body.get<std::uint64_t>();
            have_stats = true;
            break;
          case mcap::kFooter: {
            // The summary's CRC covers it from its start through the footer's own offsets.
            const auto summary_start = body.get<std::uint64_t>();
            body.get<std::uint64_t>();  // summary offset start
            const auto crc = body.get<std::uint32_t>();
            const std::size_t crc_end = at + 1 + 8 + 16;
            if (summary_start != 0 && summary_start != summary_start_) {
              damage(path_ + ": the footer puts the summary at byte " + std::to_string(summary_start) +
                     ", it starts at byte " + std::to_string(summary_start_) + " (the file is damaged)");
            } else if (summary_start != 0 && crc != 0 &&
                       mcap::crc32(0, file.data() + summary_start, crc_end - summary_start) != crc) {
              damage(path_ + ": the summary fails its CRC (the file is damaged)");
            }
            footer = true;
            break;
          }
          default: break;  // indexes and records this reader does not need
        }
      } catch (const Short&) {
        throw McapError(path_ + ": record 0x" + hex(op) + " at byte " + std::to_string(at) + " is malformed");
      }
      if (footer) {
        if (static_cast<std::size_t>(file.data() + file.size() - in.pos()) != 8 ||
            !std::equal(mcap::kMagic, mcap::kMagic + 8, in.pos())) {
          throw McapError(path_ + ": no MCAP magic after the footer");
        }
        break;
      }
    }
    if (!footer) return truncated(file.size(), "the file ends without a footer");
    if (!data_end || !have_stats) {
      damage(path_ + ": the summary lacks its data end or statistics");
    } else if (stats_messages != out_.messages.size() && out_.damaged.empty()) {
      damage(path_ + ": the statistics count " + std::to_string(stats_messages) + " messages, the file holds " +
             std::to_string(out_.messages.size()));
    }
    out_.complete = out_.damaged.empty();
    return std::move(out_);
  }

 private:
  static std::string hex(std::uint8_t v) {
    static const char* digits = "0123456789abcdef";
    return {digits[v >> 4], digits[v & 15]};
  }

  McapContents truncated(std::size_t at, const std::string& why) {
    const std::string where = path_ + ": " + why + " at byte " + std::to_string(at) + " (after " +
                              std::to_string(out_.chunks) + " complete chunks)";
    if (mode_ == ReadMode::strict) {
      throw McapError(where + "; `subtask recover` keeps them");
    }
    out_.truncation = where;
    return std::move(out_);
  }

  // Strict: the file is refused. Recover: noted, and reading goes on.
  void damage(const std::string& what) {
    if (mode_ == ReadMode::strict) throw McapError(what);
    out_.damaged.push_back(what);
  }

  // The summary repeats each schema and channel: the first record of an id is the one kept, and
  // a later one must say the same (a recovery would otherwise take a damaged copy).
  template <class Record>
  void declare(std::map<std::uint16_t, Record>& known, Record record, const char* what, std::size_t at) {
    const auto [first, added] = known.emplace(record.id, record);
    if (!added && !(first->second == record)) {
      damage(path_ + ": " + what + " " + std::to_string(record.id) + " at byte " + std::to_string(at) +
             " differs from its first record (the file is damaged)");
    }
  }

  void add(McapMessage m) {
    if (!out_.channels.count(m.channel_id)) {
      throw McapError(path_ + ": a message on channel " + std::to_string(m.channel_id) + " that was never declared");
    }
    out_.messages.push_back(std::move(m));
  }

  void chunk(In body, std::size_t at) {
    body.get<std::uint64_t>();  // start time
    body.get<std::uint64_t>();  // end time
    const auto size = body.get<std::uint64_t>();
    const auto crc = body.get<std::uint32_t>();
    const std::string compression = body.string();
    if (!compression.empty()) {
      throw McapError(path_ + ": chunk at byte " + std::to_string(at) + " uses compression '" + compression +
                      "', which this reader does not support");
    }
    const auto records_size = body.get<std::uint64_t>();
    In records = body.sub(records_size);
    const std::string where = path_ + ": chunk at byte " + std::to_string(at);
    if (size != records_size) {
      damage(where + " is malformed: " + std::to_string(records_size) + " bytes of records, " +
             std::to_string(size) + " declared");
      return;
    }
    if (crc != 0 && mcap::crc32(0, records.pos(), records_size) != crc) {
      damage(where + " fails its CRC (the file is damaged)");  // recover: skip it, keep the rest
      return;
    }
    // Parsed whole before anything is kept, so that a malformed chunk adds nothing.
    McapContents parsed;
    try {
      while (!records.empty()) {
        const auto op = records.get<std::uint8_t>();
        In rec = records.sub(records.get<std::uint64_t>());
        if (op == mcap::kMessage) parsed.messages.push_back(parse_message(rec));
        if (op == mcap::kSchema) {
          McapSchema s = parse_schema(rec);
          parsed.schemas[s.id] = s;
        }
        if (op == mcap::kChannel) {
          McapChannel c = parse_channel(rec);
          parsed.channels[c.id] = c;
        }
      }
    } catch (const Short&) {
      damage(where + " holds a malformed record (a length past the chunk's end)");
      return;
    }
    for (auto& [id, s] : parsed.schemas) declare(out_.schemas, std::move(s), "schema", at);
    for (auto& [id, c] : parsed.channels) declare(out_.channels, std::move(c), "channel", at);
    for (McapMessage& m : parsed.messages) add(std::move(m));
    ++out_.chunks;
  }

  std::string path_;
  ReadMode mode_;
  McapContents out_;
  std::size_t summary_start_ = 0;  // the byte after the data end record
};

}  // namespace

McapContents read_mcap(const std::string& path, ReadMode mode) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw McapError(path + ": cannot open");
  // One read for a regular file; a device or pipe (no size to ask) in blocks, up to kMaxStream,
  // and no further than a first block that is no MCAP.
  constexpr std::size_t kBlock = std::size_t{1} << 20, kMaxStream = std::size_t{1} << 30;
  std::vector<std::uint8_t> bytes;
  std::error_code not_regular;
  const auto size = std::filesystem::file_size(path, not_regular);
  std::size_t block = not_regular ? kBlock : static_cast<std::size_t>(size) + 1;
  for (;;) {
    const std::size_t at = bytes.size();
    bytes.resize(at + block);
    file.read(reinterpret_cast<char*>(bytes.data() + at), static_cast<std::streamsize>(block));
    bytes.resize(at + static_cast<std::size_t>(file.gcount()));
    if (!file) break;
    if (bytes.size() >= 8 && !std::equal(mcap::kMagic, mcap::kMagic + 8, bytes.begin())) break;  // parse() says what it is
    if (bytes.size() >= kMaxStream) throw McapError(path + ": not a recording (a stream of more than 1 GiB)");
    block = kBlock;
  }
  if (file.bad()) throw McapError(path + ": cannot read");
  return parse_mcap(bytes, path, mode);
}

McapContents parse_mcap(const std::vector<std::uint8_t>& bytes, const std::string& source, ReadMode mode) {
  return Parser(source, mode).parse(bytes);
}

}  // namespace subtask::recording
