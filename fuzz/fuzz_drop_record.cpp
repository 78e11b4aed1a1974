// libFuzzer target: the drop-record reader (see fuzz_inputs.hpp for how the bytes become files).
// An InputError is a clean refusal; any other exception aborts the run and is a finding.
#include "fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pds::fuzz::runDropRecord(data, size);
  return 0;
}
