// A fresh temporary directory per test object, removed with it (shared by the file-writing tests).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace pds::test {

class TempDir {
 public:
  explicit TempDir(const std::string& tag = "") {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("pds_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + (tag.empty() ? "" : "_" + tag));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace pds::test
