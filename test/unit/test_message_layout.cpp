// The serialized-message check (src/pds_replay/message_layout.hpp) on a hand-written definition
// in the gendeps form: a whole message is accepted, and every damage roscpp would trust is
// refused with its byte offset: an array count past the end (what made fuzz_bag allocate 96 GiB),
// a string length past the end, a message cut anywhere, bytes left over. (That the layout agrees
// with roscpp's own serializer on the real pds messages is test/ros/test_conversions.cpp's.)
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "pds_replay/message_layout.hpp"

namespace pds::replay {
namespace {

const char* const kDefinition = R"(# a record's metadata
string name
float64[3] inertia     # fixed: no count on the wire
pds/Stage[] stages
Header header
uint8 KIND_A=1
string LABEL=a#b
float64[] xs  # variable: uint32 count first
string[] notes

================================================================================
MSG: pds/Stage
float64 start_s
Inner inner
================================================================================
MSG: pds/Inner
int32 n
================================================================================
MSG: std_msgs/Header
uint32 seq
time stamp
string frame_id
)";

// Fewest bytes: name 4 + inertia 24 + stages 4 + header (4 + 8 + 4) + xs 4 + notes 4.
constexpr std::size_t kMinimum = 56;

class Writer {
 public:
  Writer& u32(std::uint32_t v) { return raw(&v, 4); }
  Writer& f64(double v) { return raw(&v, 8); }
  Writer& str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes += s;
    return *this;
  }
  std::string bytes;

 private:
  Writer& raw(const void* p, std::size_t n) {
    bytes.append(static_cast<const char*>(p), n);
    return *this;
  }
};

// The offset of the stages count in message(): after name ("drop": 4 + 4) and inertia (24).
constexpr std::size_t kStagesCountAt = 32;

std::string message(std::uint32_t stages_count = 2, std::uint32_t xs_count = 3) {
  Writer w;
  w.str("drop").f64(1).f64(2).f64(3);
  w.u32(stages_count);
  for (int i = 0; i < 2; ++i) w.f64(10.0 * i).u32(7);  // Stage: start_s, inner.n
  w.u32(5).f64(0.0).str("ned");                         // Header
  w.u32(xs_count);
  for (int i = 0; i < 3; ++i) w.f64(i);
  w.u32(2).str("first").str("");
  return w.bytes;
}

const MessageLayout& layout() {
  static const MessageLayout l("pds/Meta", kDefinition);
  return l;
}

TEST(MessageLayout, AcceptsAWholeMessage) {
  EXPECT_EQ(layout().whyNotAMessage(message()), "");
  EXPECT_EQ(layout().minimumBytes(), kMinimum);
  // The smallest message: every string and array empty.
  Writer w;
  w.str("").f64(0).f64(0).f64(0).u32(0).u32(0).f64(0).str("").u32(0).u32(0);
  EXPECT_EQ(w.bytes.size(), kMinimum);
  EXPECT_EQ(layout().whyNotAMessage(w.bytes), "");
}

TEST(MessageLayout, RefusesAnArrayCountPastTheEnd) {
  const std::string why = layout().whyNotAMessage(message(0xFFFF0005u));
  EXPECT_NE(why.find("byte " + std::to_string(kStagesCountAt)), std::string::npos) << why;
  EXPECT_NE(why.find("stages"), std::string::npos) << why;
  EXPECT_NE(why.find("4294901765 elements of pds/Stage"), std::string::npos) << why;
  // One element more than written: the walk runs out of bytes inside a later field.
  EXPECT_NE(layout().whyNotAMessage(message(3)), "");
  EXPECT_NE(layout().whyNotAMessage(message(2, 4)), "");
  // One fewer: bytes are read as the wrong fields, and some are left over or run short.
  EXPECT_NE(layout().whyNotAMessage(message(1)), "");
}

TEST(MessageLayout, RefusesAStringLengthPastTheEnd) {
  std::string m = message();
  const std::uint32_t huge = 0x7FFFFFFFu;
  std::memcpy(m.data(), &huge, 4);  // name's length
  const std::string why = layout().whyNotAMessage(m);
  EXPECT_NE(why.find("byte 0 "), std::string::npos) << why;
  EXPECT_NE(why.find("string name"), std::string::npos) << why;
}

TEST(MessageLayout, RefusesEveryCutAndBytesLeftOver) {
  const std::string m = message();
  for (std::size_t n = 0; n < m.size(); ++n) EXPECT_NE(layout().whyNotAMessage(m.substr(0, n)), "") << n;
  const std::string why = layout().whyNotAMessage(m + "x");
  EXPECT_NE(why.find("1 bytes left over"), std::string::npos) << why;
}

TEST(MessageLayout, RefusesADefinitionWithAnUndescribedType) {
  EXPECT_THROW(MessageLayout("pds/Meta", "pds/Missing thing\n"), std::invalid_argument);
  EXPECT_THROW(MessageLayout("pds/Loop", "Loop self\n"), std::invalid_argument);  // nests without end
}

}  // namespace
}  // namespace pds::replay
