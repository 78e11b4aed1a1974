#include "pds_replay/message_layout.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace pds::replay {
namespace {

constexpr int kMaxDepth = 32;  // message types nest a few levels; deeper means a cycle

// Wire sizes of ROS 1's fixed-size builtin types (wiki.ros.org/msg, "Field Types").
std::optional<std::size_t> builtinBytes(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes = {
      {"bool", 1},    {"int8", 1},    {"uint8", 1},   {"byte", 1},    {"char", 1},
      {"int16", 2},   {"uint16", 2},  {"int32", 4},   {"uint32", 4},  {"float32", 4},
      {"int64", 8},   {"uint64", 8},  {"float64", 8}, {"time", 8},    {"duration", 8}};
  const auto it = sizes.find(type);
  if (it == sizes.end()) return std::nullopt;
  return it->second;
}

bool isBuiltin(const std::string& type) { return type == "string" || builtinBytes(type); }

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  return std::string(s.substr(b, s.find_last_not_of(" \t\r") - b + 1));
}

// A field's type as the definition writes it, resolved the way genmsg does: "Header" is
// std_msgs/Header, a bare name is in the package of the message that uses it.
std::string resolve(const std::string& base, const std::string& owner) {
  if (isBuiltin(base) || base.find('/') != std::string::npos) return base;
  if (base == "Header") return "std_msgs/Header";
  return owner.substr(0, owner.find('/')) + "/" + base;
}

std::uint32_t readU32(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, sizeof v);  // ROS serializes little-endian, as this machine is
  return v;
}

}  // namespace

MessageLayout::MessageLayout(const std::string& type, const std::string& full_definition) : root_(type) {
  std::string owner = type;
  types_[owner];
  std::istringstream in(full_definition);
  for (std::string raw; std::getline(in, raw);) {
    const std::string line = trim(raw);
    if (line.empty() || line.find_first_not_of('=') == std::string::npos) continue;
    if (line.rfind("MSG:", 0) == 0) {
      owner = trim(std::string_view(line).substr(4));
      types_[owner];
      continue;
    }
    const auto hash = line.find('#'), eq = line.find('=');
    if (eq != std::string::npos && eq < hash) continue;  // a constant: not on the wire
    std::istringstream tokens(line.substr(0, hash));
    std::string type_token, name;
    if (!(tokens >> type_token >> name)) continue;  // a comment line
    Field f;
    f.name = name;
    const auto bracket = type_token.find('[');
    if (bracket != std::string::npos) {
      const std::string inside = type_token.substr(bracket + 1, type_token.size() - bracket - 2);
      if (inside.empty()) {
        f.count = Count::kVariable;
      } else {
        f.count = Count::kFixed;
        f.fixed_count = std::stoul(inside);
      }
      type_token = type_token.substr(0, bracket);
    }
    f.type = resolve(type_token, owner);
    types_[owner].push_back(f);
  }
  for (const auto& [owner_type, fields] : types_)
    for (const Field& f : fields)
      if (!isBuiltin(f.type) && !types_.count(f.type))
        throw std::invalid_argument("message definition of " + type + ": field " + f.name + " of " + owner_type +
                                    " has type " + f.type + ", which the definition does not describe");
  for (const auto& [t, fields] : types_) facts_[t] = {countLeastBytes(t, 0), countFixedSize(t)};  // throws on a cycle
}

std::size_t MessageLayout::countLeastBytes(const std::string& type, int depth) const {
  if (depth > kMaxDepth) throw std::invalid_argument("message definition of " + root_ + ": " + type + " nests without end");
  if (type == "string") return 4;
  if (const auto size = builtinBytes(type)) return *size;
  std::size_t n = 0;
  for (const Field& f : types_.at(type))
    if (f.count == Count::kVariable) n += 4;
    else n += countLeastBytes(f.type, depth + 1) * (f.count == Count::kFixed ? f.fixed_count : 1);
  return n;
}

bool MessageLayout::countFixedSize(const std::string& type) const {
  if (type == "string") return false;
  if (builtinBytes(type)) return true;
  for (const Field& f : types_.at(type))
    if (f.count == Count::kVariable || !countFixedSize(f.type)) return false;
  return true;
}

std::size_t MessageLayout::leastBytes(const std::string& type) const {
  if (type == "string") return 4;
  if (const auto size = builtinBytes(type)) return *size;
  return facts_.at(type).least_bytes;
}

bool MessageLayout::fixedSize(const std::string& type) const {
  if (type == "string") return false;
  return builtinBytes(type) || facts_.at(type).fixed_size;
}

struct MessageLayout::Walk {
  const MessageLayout& layout;
  std::string_view bytes;
  std::size_t at = 0;
  std::string why;

  std::size_t left() const { return bytes.size() - at; }

  bool fail(std::size_t where, const std::string& what) {
    why = "byte " + std::to_string(where) + " of the message: " + what;
    return false;
  }

  bool take(std::size_t n, const std::string& path) {
    if (left() < n) return fail(at, "it ends inside field " + path);
    at += n;
    return true;
  }

  bool count(const std::string& path, std::uint32_t& n) {
    if (!take(4, path)) return false;
    n = readU32(bytes, at - 4);
    return true;
  }

  bool one(const std::string& type, const std::string& path) {
    if (type == "string") {
      std::uint32_t n = 0;
      if (!count(path, n)) return false;
      if (n > left()) return fail(at - 4, "string " + path + " of " + std::to_string(n) + " bytes, " +
                                              std::to_string(left()) + " are left");
      at += n;
      return true;
    }
    if (const auto size = builtinBytes(type)) return take(*size, path);
    for (const Field& f : layout.types_.at(type))
      if (!field(f, path.empty() ? f.name : path + "." + f.name)) return false;
    return true;
  }

  bool elements(const Field& f, std::uint64_t n, const std::string& path) {
    if (layout.fixedSize(f.type)) {
      const std::size_t each = layout.leastBytes(f.type);  // exact: the type has a fixed size
      if (each != 0 && n > left() / each)
        return fail(at, path + ": " + std::to_string(n) + " elements of " + f.type + " (" + std::to_string(each) +
                            " bytes each), " + std::to_string(left()) + " bytes are left");
      at += n * each;
      return true;
    }
    for (std::uint64_t i = 0; i < n; ++i)
      if (!one(f.type, path + "[" + std::to_string(i) + "]")) return false;
    return true;
  }

  bool field(const Field& f, const std::string& path) {
    if (f.count == Count::kOne) return one(f.type, path);
    if (f.count == Count::kFixed) return elements(f, f.fixed_count, path);
    std::uint32_t n = 0;
    if (!count(path, n)) return false;
    // Refused before roscpp resizes to n: every element takes at least this many bytes.
    const std::size_t least = std::max<std::size_t>(1, layout.leastBytes(f.type));
    if (n > left() / least)
      return fail(at - 4, path + ": an array of " + std::to_string(n) + " elements of " + f.type + " (at least " +
                              std::to_string(least) + " bytes each), " + std::to_string(left()) + " bytes are left");
    return elements(f, n, path);
  }
};

std::string MessageLayout::whyNotAMessage(std::string_view bytes) const {
  Walk w{*this, bytes, 0, ""};
  if (!w.one(root_, "")) return w.why;
  if (w.at != bytes.size())
    return "byte " + std::to_string(w.at) + " of the message: " + std::to_string(bytes.size() - w.at) +
           " bytes left over after a whole " + root_;
  return "";
}

}  // namespace pds::replay
