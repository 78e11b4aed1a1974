// A structural check of a rosbag 2.0 file before rosbag reads it. rosbag trusts the lengths in a
// file: a damaged record length makes it allocate up to 4 GiB (and a damaged index position
// makes it read from the middle of a record). This walks every record, those inside chunks too
// (a compressed chunk is decompressed first), and refuses, with the byte offset, a length that
// runs past the end of the file, its chunk or its header (a connection's data is a header too), a
// field without '=', a chunk that claims more than kMaxChunkBytes uncompressed or decompresses to
// another size, and an index or chunk position that is not the start of a record.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace pds::replay {

inline constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;

// Decompresses one chunk's data, `compression` as the chunk names it ("bz2", "lz4"), into at most
// `size` bytes; throws std::runtime_error saying why it cannot. The codecs are rosbag's libraries,
// so the ROS side supplies it (rosio::decompressBagChunk).
using ChunkDecompressor =
    std::function<std::string(const std::string& compression, std::string_view data, std::uint64_t size)>;

// Throws pds::InputError naming the bag and the byte offset of the first fault.
void checkBagStructure(const std::filesystem::path& bag, const ChunkDecompressor& decompress);

}  // namespace pds::replay
