// The bag entry of the fuzz targets (see fuzz_inputs.hpp); the ROS half, kept apart so the
// drop-record and scenario entries link no catkin library.
#include "fuzz/fuzz_inputs.hpp"
#include "pds_common/input_error.hpp"
#include "pds_replay/record_bag_ros.hpp"

namespace pds::fuzz {

Result runBag(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path bag = scratchDirectory() / "drop.bag";
  writeBytes(bag, std::string_view(reinterpret_cast<const char*>(data), size));
  Result r;
  try {
    rosio::recordFromBag(bag);
  } catch (const InputError& e) {
    r.outcome = Outcome::kRefused;
    r.message = e.what();
    r.file = e.file();
  }
  return r;
}

}  // namespace pds::fuzz
