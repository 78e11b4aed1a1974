#include "pds_replay/bag_chunk_decompression_ros.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <limits>
#include <stdexcept>

namespace pds::rosio {

std::string decompressBagChunk(const std::string& compression, std::string_view data, std::uint64_t size) {
  constexpr std::uint64_t kMaxLength = std::numeric_limits<unsigned int>::max();
  if (size > kMaxLength || data.size() > kMaxLength)
    throw std::runtime_error("a chunk of more than " + std::to_string(kMaxLength) + " bytes");
  std::string out(size, '\0');
  unsigned int length = static_cast<unsigned int>(size);
  // The codecs take non-const pointers but only read the source.
  char* source = const_cast<char*>(data.data());
  const auto source_length = static_cast<unsigned int>(data.size());
  if (compression == "bz2") {
    const int rc = BZ2_bzBuffToBuffDecompress(out.data(), &length, source, source_length, 0, 0);
    if (rc == BZ_OUTBUFF_FULL) throw std::runtime_error("it decompresses to more than its size");
    if (rc != BZ_OK) throw std::runtime_error("libbz2 error " + std::to_string(rc));
  } else if (compression == "lz4") {
    const int rc = roslz4_buffToBuffDecompress(source, source_length, out.data(), &length);
    if (rc == ROSLZ4_OUTPUT_SMALL) throw std::runtime_error("it decompresses to more than its size");
    if (rc != ROSLZ4_OK) throw std::runtime_error("roslz4 error " + std::to_string(rc));
  } else {
    throw std::runtime_error("unknown compression '" + compression + "' (rosbag writes none, bz2 or lz4)");
  }
  out.resize(length);
  return out;
}

}  // namespace pds::rosio
