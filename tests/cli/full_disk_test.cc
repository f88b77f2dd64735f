// A full disk: every export, and an analysis into a new run, on a file system with no space left
// (a small tmpfs, mounted by the test: it needs root, as in CI) fails with one line naming the file
// and leaves nothing behind — no partial file under its final name, no temporary. With the space
// back, the same commands write their files.

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "test_support.h"
#include "whole_files.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;

const fs::path kDelft = testing::sharedDir() / "data/real/delft";

// A tmpfs of `bytes` at `folder` for the object's lifetime.
class SmallFileSystem {
 public:
  SmallFileSystem(const fs::path& folder, std::size_t bytes) : folder_(folder) {
    fs::create_directories(folder);
    const std::string options = "size=" + std::to_string(bytes);
    mounted_ = mount("tmpfs", folder.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) == 0;
    if (!mounted_) error_ = std::strerror(errno);
  }
  ~SmallFileSystem() {
    if (mounted_) umount2(folder_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }

  // Fills the file system to the last byte with one file, `filler`.
  static void fill(const fs::path& filler) {
    const int fd = open(filler.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0) << filler << ": " << std::strerror(errno);
    const std::string block(4096, 'x');
    for (std::size_t size = block.size(); size > 0; size /= 2)
      while (write(fd, block.data(), size) == static_cast<ssize_t>(size)) {
      }
    close(fd);
  }

 private:
  fs::path folder_;
  bool mounted_ = false;
  std::string error_;
};

// Names in `folder` other than the filler.
std::vector<std::string> entriesBesides(const fs::path& folder, const std::string& filler) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.path().filename() != filler) names.push_back(fs::relative(entry.path(), folder).string());
  return names;
}

TEST(FullDisk, EveryExportAndAnAnalysisFailInOneLineAndLeaveNothing) {
  testing::TempDir dir;
  const fs::path run = dir / "run";
  const auto analysed = runAerialLift({"--quiet", "analyse", "--points", (kDelft / "ahn3_delft_east.las").string(), "--crs",
                                       "EPSG:7415", "--footprints", (kDelft / "bgt_pand_east.gpkg").string(), "--footprint-id",
                                       "identificatiebagpnd", "--out", run.string()});
  ASSERT_EQ(analysed.exit_code, 0) << analysed.err;

  const fs::path disk = dir / "disk";
  const SmallFileSystem small(disk, 32 << 20);
  if (!small.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (" << small.error() << "): run the suite as root";
  SmallFileSystem::fill(disk / "filler");

  const std::vector<std::pair<std::string, std::string>> exports = {
      {"las", "points.las"},         {"ply", "points.ply"},          {"draco", "points.drc"},
      {"meshes", "meshes"},          {"cityjson", "buildings.city.json"}, {"geojson", "buildings.geojson"},
      {"gpkg", "buildings.gpkg"},    {"csv", "buildings.csv"},       {"report", "report.html"},
      {"gltf", "buildings.glb"},     {"3dtiles", "tiles3d"},         {"viewer", "viewer"}};
  for (const auto& [format, name] : exports) {
    const auto full = runAerialLift({"--quiet", "export", run.string(), "--format", format, "--out", (disk / name).string()});
    EXPECT_NE(full.exit_code, 0) << format << " wrote onto a full disk";
    EXPECT_EQ(testing::countLines(full.err), 1) << format << ": " << full.err;
    EXPECT_NE(full.err.find((disk / name).string()), std::string::npos) << format << ": " << full.err;
    EXPECT_LT(full.err.size(), 300u) << format << ": " << full.err;
    EXPECT_TRUE(full.err.find("no space left") != std::string::npos || full.err.find("disk is full") != std::string::npos)
        << format << ": " << full.err;
    EXPECT_EQ(entriesBesides(disk, "filler"), std::vector<std::string>{}) << format << " left output behind";
  }
  const auto new_run = runAerialLift({"--quiet", "analyse", "--points", (kDelft / "ahn3_delft_east.las").string(), "--crs",
                                      "EPSG:7415", "--out", (disk / "run").string()});
  EXPECT_NE(new_run.exit_code, 0);
  EXPECT_EQ(testing::countLines(new_run.err), 1) << new_run.err;
  if (fs::exists(disk / "run")) {
    EXPECT_EQ(testing::problemsWithOutputs(disk / "run"), std::vector<std::string>{});
  }

  // With space again the same exports are written whole.
  fs::remove(disk / "filler");
  fs::remove_all(disk / "run");
  for (const auto& [format, name] : exports) {
    const auto written = runAerialLift({"--quiet", "export", run.string(), "--format", format, "--out", (disk / name).string()});
    EXPECT_EQ(written.exit_code, 0) << format << ": " << written.err;
  }
  EXPECT_EQ(testing::problemsWithOutputs(disk), std::vector<std::string>{});
}

}  // namespace
}  // namespace aerial_lift
