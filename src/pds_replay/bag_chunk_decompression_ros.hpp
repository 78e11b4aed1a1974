// Decompresses a rosbag chunk with rosbag's own codecs (libbz2, roslz4), for
// replay::checkBagStructure to walk the records inside before rosbag reads them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace pds::rosio {

// The chunk's `size` bytes (a replay::ChunkDecompressor); throws std::runtime_error naming the
// codec's error, an unknown compression, or data that decompresses to more than `size` bytes.
std::string decompressBagChunk(const std::string& compression, std::string_view data, std::uint64_t size);

}  // namespace pds::rosio
