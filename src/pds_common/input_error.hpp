// Typed error for bad input: names the file, the place in it (line or key) and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace pds {

class InputError : public std::runtime_error {
 public:
  // where: "line 12", "key stages[2].area_m2", or "" when the whole file is at fault.
  InputError(std::string file, std::string where, const std::string& what)
      : std::runtime_error(format(file, where, what)), file_(std::move(file)), where_(std::move(where)) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }

 private:
  static std::string format(const std::string& file, const std::string& where, const std::string& what) {
    std::string msg = file.empty() ? std::string("<input>") : file;
    if (!where.empty()) msg += ": " + where;
    return msg + ": " + what;
  }
  std::string file_;
  std::string where_;
};

}  // namespace pds
