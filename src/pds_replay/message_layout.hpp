// The wire layout of a ROS 1 message type, read from its full definition text (the form of
// ros::message_traits::Definition and of a bag connection's message_definition: the type's own
// fields, then one "MSG: pkg/Type" section per type it uses), and a check of serialized bytes
// against it. roscpp's deserializer trusts every length in the bytes: an array count it reads is
// resized to before a single element is read, so one damaged count in a bag makes it allocate
// up to 4 Gi elements. The check walks the bytes and refuses, with the byte offset, any string or
// array longer than what is left of the message, a message cut short, and bytes left over.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace pds::replay {

class MessageLayout {
 public:
  // type: "pkg/Type", the type full_definition describes first. Throws std::invalid_argument on a
  // field type it cannot resolve (a definition is compiled in, so that is a programming error).
  MessageLayout(const std::string& type, const std::string& full_definition);

  // "" when `bytes` is exactly one serialized message of this type, else what is wrong and where.
  std::string whyNotAMessage(std::string_view bytes) const;

  // The fewest bytes a message of this type serializes to (every string and array empty).
  std::size_t minimumBytes() const { return leastBytes(root_); }

 private:
  enum class Count { kOne, kFixed, kVariable };
  struct Field {
    std::string name;
    std::string type;  // a builtin ("float64", "string", ...) or "pkg/Type"
    Count count = Count::kOne;
    std::size_t fixed_count = 0;
  };
  struct Walk;

  // What the walk asks of a complex type, found once when the definition is read.
  struct TypeFacts {
    std::size_t least_bytes = 0;  // every string and array empty
    bool fixed_size = true;       // no string or [] inside: its size is least_bytes
  };

  std::size_t countLeastBytes(const std::string& type, int depth) const;  // recursive, for facts_
  bool countFixedSize(const std::string& type) const;                     // recursive, for facts_
  std::size_t leastBytes(const std::string& type) const;  // one element: a builtin's size or facts_
  bool fixedSize(const std::string& type) const;

  std::string root_;
  std::map<std::string, std::vector<Field>> types_;  // complex types only
  std::map<std::string, TypeFacts> facts_;          // the same keys
};

}  // namespace pds::replay
