// A structural check of a rosbag 2.0 file before rosbag reads it. rosbag trusts the lengths in a
// file: a damaged record length makes it allocate up to 4 GiB (and a damaged index position
// makes it read from the middle of a record). This walks every record and refuses, with the byte
// offset, a length that runs past the end of the file, its chunk or its header (a connection's
// data is a header too), a field without '=', a
// chunk that claims more than kMaxChunkBytes uncompressed, and an index or chunk position that
// is not the start of a record. It does not decompress chunks: their contents are rosbag's to check.
#pragma once

#include <cstdint>
#include <filesystem>

namespace pds::replay {

inline constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;

// Throws pds::InputError naming the bag and the byte offset of the first fault.
void checkBagStructure(const std::filesystem::path& bag);

}  // namespace pds::replay
