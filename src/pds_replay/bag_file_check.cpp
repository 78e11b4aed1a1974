#include "pds_replay/bag_file_check.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "pds_common/input_error.hpp"

namespace pds::replay {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
constexpr std::uint8_t kOpBagHeader = 0x03, kOpIndexData = 0x04, kOpChunk = 0x05, kOpChunkInfo = 0x06,
                        kOpConnection = 0x07;
constexpr std::uint64_t kIndexEntryBytes = 12;     // time (8) + offset into the chunk (4)
constexpr std::uint64_t kChunkInfoEntryBytes = 8;  // connection id (4) + its message count (4)

// The bytes one walk reads: the whole file, or one chunk's records (offsets from the chunk's data;
// those of a compressed chunk are its decompressed bytes).
struct Region {
  std::string_view bytes;
  std::uint64_t file_offset = 0;                  // where `bytes` begin in the file
  std::optional<std::uint64_t> compressed_chunk;  // the offset of the chunk record, when compressed
  const char* name = "file";
};

class BagWalker {
 public:
  BagWalker(std::string file, std::string bytes, const ChunkDecompressor& decompress)
      : file_(std::move(file)), bytes_(std::move(bytes)), decompress_(decompress) {}

  void check() {
    const Region file{bytes_, 0, std::nullopt, "file"};
    if (bytes_.compare(0, kMagic.size(), kMagic) != 0)
      fail(file, 0, "not a rosbag 2.0 file (expected it to begin with '#ROSBAG V2.0')");
    walkFile(file);
    if (index_pos_ && *index_pos_ == 0)
      fail(file, header_offset_, "index_pos is 0: the bag was not closed (rosbag reindex may repair it)");
    if (index_pos_ && *index_pos_ != bytes_.size() && !record_starts_.count(*index_pos_))
      fail(file, header_offset_,
           "the bag header's index_pos " + std::to_string(*index_pos_) + " is not the start of a record");
    for (const auto& [pos, where] : chunk_positions_)
      if (!chunk_starts_.count(pos))
        fail(file, where, "a chunk info's chunk_pos " + std::to_string(pos) + " is not the start of a chunk");
  }

 private:
  [[noreturn]] void fail(const Region& r, std::uint64_t at, const std::string& what) const {
    const std::string where =
        r.compressed_chunk ? "byte " + std::to_string(at) + " of the chunk at byte " +
                                 std::to_string(*r.compressed_chunk) + " once decompressed"
                           : "byte " + std::to_string(r.file_offset + at);
    throw InputError(file_, where, "damaged bag: " + what);
  }

  static std::uint32_t u32(const Region& r, std::uint64_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, r.bytes.data() + at, sizeof v);  // rosbag writes little-endian, as this machine is
    return v;
  }

  // Reads one length-prefixed block at `at` that must end by `end`; returns its end.
  std::uint64_t block(const Region& r, std::uint64_t at, std::uint64_t end, const char* what) const {
    if (end - at < 4) fail(r, at, std::string("the ") + r.name + " ends inside the length of a " + what);
    const std::uint64_t len = u32(r, at);
    if (len > end - at - 4)
      fail(r, at, std::string("a ") + what + " of " + std::to_string(len) + " bytes runs past the end of its " +
                      (std::string_view(what) == "header field" ? "header" : r.name));
    return at + 4 + len;
  }

  std::map<std::string, std::string_view> fields(const Region& r, std::uint64_t at, std::uint64_t end) const {
    std::map<std::string, std::string_view> out;
    while (at < end) {
      const std::uint64_t next = block(r, at, end, "header field");
      const std::string_view field = r.bytes.substr(at + 4, next - at - 4);
      const auto eq = field.find('=');
      if (eq == std::string_view::npos) fail(r, at, "a header field without '='");
      out.emplace(std::string(field.substr(0, eq)), field.substr(eq + 1));
      at = next;
    }
    return out;
  }

  static std::optional<std::uint64_t> integer(const std::map<std::string, std::string_view>& f, const char* name) {
    const auto it = f.find(name);
    if (it == f.end()) return std::nullopt;
    std::uint64_t v = 0;
    if (it->second.size() == 4 || it->second.size() == 8) std::memcpy(&v, it->second.data(), it->second.size());
    else return std::nullopt;
    return v;
  }

  struct Record {
    std::uint64_t start, data_begin, data_end;
    std::uint8_t op;
    std::map<std::string, std::string_view> fields;
  };

  Record record(const Region& r, std::uint64_t at) const {
    const std::uint64_t header_end = block(r, at, r.bytes.size(), "record header");
    Record rec{at, header_end + 4, block(r, header_end, r.bytes.size(), "record's data"), 0,
               fields(r, at + 4, header_end)};
    const auto op = rec.fields.find("op");
    if (op == rec.fields.end() || op->second.size() != 1) fail(r, at, "a record without a one-byte 'op' field");
    rec.op = static_cast<std::uint8_t>(op->second[0]);
    return rec;
  }

  void walkFile(const Region& file) {
    for (std::uint64_t at = kMagic.size(); at < file.bytes.size();) {
      const Record rec = record(file, at);
      record_starts_.insert(rec.start);
      if (rec.op == kOpBagHeader) {
        header_offset_ = rec.start;
        index_pos_ = integer(rec.fields, "index_pos");
        if (!index_pos_) fail(file, rec.start, "a bag header without an 8-byte index_pos");
      } else if (rec.op == kOpChunk) {
        chunk_starts_.insert(rec.start);
        chunk_records_ = chunkRecords(file, rec);
      } else if (rec.op == kOpIndexData) {
        checkIndex(file, rec);
      } else if (rec.op == kOpConnection) {
        fields(file, rec.data_begin, rec.data_end);  // its data is a header too (topic, type, definition)
      } else if (rec.op == kOpChunkInfo) {
        const auto pos = integer(rec.fields, "chunk_pos");
        if (!pos) fail(file, rec.start, "a chunk info without an 8-byte chunk_pos");
        // rosbag reads `count` (connection, message count) pairs from the data.
        const auto count = integer(rec.fields, "count");
        const std::uint64_t bytes = rec.data_end - rec.data_begin;
        if (!count || bytes % kChunkInfoEntryBytes != 0 || *count != bytes / kChunkInfoEntryBytes)
          fail(file, rec.start, "a chunk info whose count is not its number of entries");
        chunk_positions_.emplace_back(*pos, rec.start);
      }
      at = rec.data_end;
    }
  }

  // The offsets of the records inside one chunk, each record checked.
  std::set<std::uint64_t> chunkRecords(const Region& file, const Record& chunk) const {
    const auto size = integer(chunk.fields, "size");
    const auto compression = chunk.fields.find("compression");
    if (!size || compression == chunk.fields.end()) fail(file, chunk.start, "a chunk without its size and compression");
    if (*size > kMaxChunkBytes)
      fail(file, chunk.start, "a chunk that claims " + std::to_string(*size) + " bytes uncompressed (at most " +
                                  std::to_string(kMaxChunkBytes) + " are accepted)");
    const std::string_view data = file.bytes.substr(chunk.data_begin, chunk.data_end - chunk.data_begin);
    const std::string how(compression->second);
    std::string decompressed;
    Region inner{data, chunk.data_begin, std::nullopt, "chunk"};
    if (how != "none") {
      try {
        decompressed = decompress_(how, data, *size);
      } catch (const std::runtime_error& e) {
        fail(file, chunk.start, "a chunk whose " + how + " data does not decompress: " + e.what());
      }
      inner = Region{decompressed, 0, chunk.start, "chunk"};
    }
    if (inner.bytes.size() != *size)
      fail(file, chunk.start, "a chunk of " + std::to_string(inner.bytes.size()) + " bytes" +
                                  (how != "none" ? " once decompressed" : "") + " that claims " +
                                  std::to_string(*size));
    std::set<std::uint64_t> starts;
    for (std::uint64_t at = 0; at < inner.bytes.size();) {
      const Record rec = record(inner, at);
      if (rec.op == kOpChunk) fail(inner, at, "a chunk inside a chunk");
      if (rec.op == kOpConnection) fields(inner, rec.data_begin, rec.data_end);
      starts.insert(at);
      at = rec.data_end;
    }
    return starts;
  }

  // Index entries point into the chunk before them, at one of its records; rosbag reads as many
  // as the record's count says, so the count must be what the data holds.
  void checkIndex(const Region& file, const Record& index) const {
    if ((index.data_end - index.data_begin) % kIndexEntryBytes != 0)
      fail(file, index.start, "index data that is not whole entries");
    const auto count = integer(index.fields, "count");
    if (!count || *count != (index.data_end - index.data_begin) / kIndexEntryBytes)
      fail(file, index.start, "index data whose count is not its number of entries");
    for (std::uint64_t at = index.data_begin; at < index.data_end; at += kIndexEntryBytes) {
      const std::uint64_t offset = u32(file, at + 8);
      if (!chunk_records_.count(offset))
        fail(file, at, "an index entry whose offset " + std::to_string(offset) + " is not a record of its chunk");
    }
  }

  std::string file_;
  std::string bytes_;
  const ChunkDecompressor& decompress_;
  std::set<std::uint64_t> chunk_records_;  // record offsets within the last chunk walked
  std::set<std::uint64_t> record_starts_, chunk_starts_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> chunk_positions_;  // chunk_pos, where it was named
  std::optional<std::uint64_t> index_pos_;
  std::uint64_t header_offset_ = 0;
};

}  // namespace

void checkBagStructure(const std::filesystem::path& bag, const ChunkDecompressor& decompress) {
  std::ifstream in(bag, std::ios::binary);
  if (!in) throw InputError(bag.string(), "", "cannot open the bag for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BagWalker(bag.string(), std::move(bytes), decompress).check();
}

}  // namespace pds::replay
