#pragma once
// A fresh folder under the system temp dir for one test, removed with everything in it when
// the test ends: tests clean up what they make.

#include <stdlib.h>

#include <filesystem>
#include <string>

namespace fourlegs::testing {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "fourlegs-test") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace fourlegs::testing
