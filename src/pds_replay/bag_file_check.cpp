#include "pds_replay/bag_file_check.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "pds_common/input_error.hpp"

namespace pds::replay {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
constexpr std::uint8_t kOpBagHeader = 0x03, kOpIndexData = 0x04, kOpChunk = 0x05, kOpChunkInfo = 0x06,
                        kOpConnection = 0x07;
constexpr std::uint64_t kIndexEntryBytes = 12;  // time (8) + offset into the chunk (4)

class BagWalker {
 public:
  BagWalker(std::string file, std::string bytes) : file_(std::move(file)), bytes_(std::move(bytes)) {}

  void check() {
    if (bytes_.compare(0, kMagic.size(), kMagic) != 0)
      fail(0, "not a rosbag 2.0 file (expected it to begin with '#ROSBAG V2.0')");
    walk(kMagic.size(), bytes_.size(), true);
    if (index_pos_ && *index_pos_ == 0)
      fail(header_offset_, "index_pos is 0: the bag was not closed (rosbag reindex may repair it)");
    if (index_pos_ && *index_pos_ != bytes_.size() && !record_starts_.count(*index_pos_))
      fail(header_offset_, "the bag header's index_pos " + std::to_string(*index_pos_) + " is not the start of a record");
    for (const auto& [pos, where] : chunk_positions_)
      if (!chunk_starts_.count(pos))
        fail(where, "a chunk info's chunk_pos " + std::to_string(pos) + " is not the start of a chunk");
  }

 private:
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const {
    throw InputError(file_, "byte " + std::to_string(offset), "damaged bag: " + what);
  }

  std::uint32_t u32(std::uint64_t at) const {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes_.data() + at, sizeof v);  // rosbag writes little-endian, as this machine is
    return v;
  }

  // Reads one length-prefixed block at `at` that must end by `end`; returns its end.
  std::uint64_t block(std::uint64_t at, std::uint64_t end, const char* what, const char* within) const {
    if (end - at < 4) fail(at, std::string("the file ends inside the length of a ") + what);
    const std::uint64_t len = u32(at);
    if (len > end - at - 4)
      fail(at, std::string("a ") + what + " of " + std::to_string(len) + " bytes runs past the end of its " + within);
    return at + 4 + len;
  }

  std::map<std::string, std::string_view> fields(std::uint64_t at, std::uint64_t end) const {
    std::map<std::string, std::string_view> out;
    while (at < end) {
      const std::uint64_t next = block(at, end, "header field", "header");
      const std::string_view field(bytes_.data() + at + 4, next - at - 4);
      const auto eq = field.find('=');
      if (eq == std::string_view::npos) fail(at, "a header field without '='");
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

  void walk(std::uint64_t at, std::uint64_t end, bool top_level) {
    while (at < end) {
      const std::uint64_t start = at;
      const char* within = top_level ? "file" : "chunk";
      const std::uint64_t header_end = block(at, end, "record header", within);
      const auto f = fields(at + 4, header_end);
      const std::uint64_t data_end = block(header_end, end, "record's data", within);
      const auto op = f.find("op");
      if (op == f.end() || op->second.size() != 1) fail(start, "a record without a one-byte 'op' field");
      const auto code = static_cast<std::uint8_t>(op->second[0]);
      if (top_level) record_starts_.insert(start);
      else inner_found_.push_back(start);
      if (code == kOpBagHeader && top_level) {
        header_offset_ = start;
        index_pos_ = integer(f, "index_pos");
        if (!index_pos_) fail(start, "a bag header without an 8-byte index_pos");
      } else if (code == kOpChunk) {
        if (!top_level) fail(start, "a chunk inside a chunk");
        chunk_starts_.insert(start);
        const auto size = integer(f, "size");
        const auto compression = f.find("compression");
        if (!size || compression == f.end()) fail(start, "a chunk without its size and compression");
        if (*size > kMaxChunkBytes)
          fail(start, "a chunk that claims " + std::to_string(*size) + " bytes uncompressed (at most " +
                          std::to_string(kMaxChunkBytes) + " are accepted)");
        const std::uint64_t data_begin = header_end + 4;
        chunk_size_ = *size;
        chunk_compressed_ = compression->second != "none";
        inner_starts_.clear();
        if (!chunk_compressed_) {
          if (*size != data_end - data_begin) fail(start, "an uncompressed chunk whose size is not its data's");
          walk(data_begin, data_end, false);
          for (const std::uint64_t inner : inner_found_) inner_starts_.insert(inner - data_begin);
          inner_found_.clear();
        }
      } else if (code == kOpIndexData && top_level) {
        checkIndex(start, header_end + 4, data_end);
      } else if (code == kOpConnection) {
        fields(header_end + 4, data_end);  // its data is a header too (topic, type, definition)
      } else if (code == kOpChunkInfo) {
        const auto pos = integer(f, "chunk_pos");
        if (!pos) fail(start, "a chunk info without an 8-byte chunk_pos");
        chunk_positions_.emplace_back(*pos, start);
      }
      at = data_end;
    }
  }

  // Index entries point into the chunk before them: at a record when it is uncompressed.
  void checkIndex(std::uint64_t start, std::uint64_t data_begin, std::uint64_t data_end) const {
    if ((data_end - data_begin) % kIndexEntryBytes != 0) fail(start, "index data that is not whole entries");
    for (std::uint64_t at = data_begin; at < data_end; at += kIndexEntryBytes) {
      const std::uint64_t offset = u32(at + 8);
      if (chunk_compressed_ ? offset >= chunk_size_ : !inner_starts_.count(offset))
        fail(at, "an index entry whose offset " + std::to_string(offset) + " is not a record of its chunk");
    }
  }

  std::string file_;
  std::string bytes_;
  std::uint64_t chunk_size_ = 0;  // of the last chunk walked
  bool chunk_compressed_ = false;
  std::set<std::uint64_t> inner_starts_;  // record offsets within the last uncompressed chunk
  std::vector<std::uint64_t> inner_found_;
  std::set<std::uint64_t> record_starts_, chunk_starts_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> chunk_positions_;  // chunk_pos, where it was named
  std::optional<std::uint64_t> index_pos_;
  std::uint64_t header_offset_ = 0;
};

}  // namespace

void checkBagStructure(const std::filesystem::path& bag) {
  std::ifstream in(bag, std::ios::binary);
  if (!in) throw InputError(bag.string(), "", "cannot open the bag for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BagWalker(bag.string(), std::move(bytes)).check();
}

}  // namespace pds::replay
