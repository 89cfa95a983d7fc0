// Status files and results.json are written whole or not at all, and a failed write is said,
// never lost in silence: a full disk (a temp file that is /dev/full), a missing folder.

#include "support/temp_dir.hpp"

#include <fourlegs/runtime/shell.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fourlegs::runtime {
namespace {

namespace fs = std::filesystem;
using fourlegs::testing::TempDir;

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The temp file beside `path` made a link to /dev/full: every write to it fails with ENOSPC,
// as on a full file system, without root.
void fill_the_disk_for(const fs::path& path) { fs::create_symlink("/dev/full", path.string() + ".tmp"); }

TEST(WriteStatusFile, WritesTheWholeFileAndLeavesNoTempFile) {
  TempDir temp;
  const fs::path path = temp.path() / "status.json";
  EXPECT_FALSE(write_status_file(path.string(), {{"frame", 12}}));
  EXPECT_EQ(nlohmann::json::parse(read_all(path))["frame"], 12);
  EXPECT_FALSE(write_status_file(path.string(), {{"frame", 13}}, true));
  EXPECT_EQ(nlohmann::json::parse(read_all(path))["frame"], 13);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(WriteStatusFile, AFullDiskIsNamedAndTheOldFileKept) {
  TempDir temp;
  const fs::path path = temp.path() / "results.json";
  ASSERT_FALSE(write_status_file(path.string(), {{"score", "1-0"}}));
  fill_the_disk_for(path);
  const auto error = write_status_file(path.string(), {{"score", "2-0"}}, true);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("cannot write " + path.string()), std::string::npos) << *error;
  EXPECT_NE(error->find("writing its temp file failed: No space left on device"), std::string::npos) << *error;
  EXPECT_EQ(nlohmann::json::parse(read_all(path))["score"], "1-0") << "never an empty or half file";
  EXPECT_FALSE(fs::exists(fs::symlink_status(path.string() + ".tmp"))) << "the temp file is removed";
}

TEST(WriteStatusFile, AMissingFolderIsNamed) {
  TempDir temp;
  const fs::path path = temp.path() / "gone" / "status.json";
  const auto error = write_status_file(path.string(), {{"frame", 1}});
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("cannot write " + path.string() + ": creating its temp file failed: No such file"),
            std::string::npos)
      << *error;
  EXPECT_FALSE(write_status_file("", {{"frame", 1}})) << "no path, nothing to write";
}

TEST(StatusFile, CountsFailedWritesAndTheNextGoodWriteSaysHowMany) {
  TempDir temp;
  const fs::path path = temp.path() / "robot.status.json";
  StatusFile status(path.string());
  fill_the_disk_for(path);
  EXPECT_FALSE(status.write({{"frames", 1}}));
  fill_the_disk_for(path);  // the failed write removed its temp file
  EXPECT_FALSE(status.write({{"frames", 2}}, true));
  EXPECT_EQ(status.failures(), 2u);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(status.write({{"frames", 3}}));
  const auto written = nlohmann::json::parse(read_all(path));
  EXPECT_EQ(written["frames"], 3);
  EXPECT_EQ(written["status_write_failures"], 2);
}

}  // namespace
}  // namespace fourlegs::runtime
