#include "aerial_lift/fusion/segmenter_runner.h"

#include <unistd.h>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/image_io.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/core/scratch_path.h"
#include "aerial_lift/core/subprocess.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t pos = text.find(from); pos != std::string::npos; pos = text.find(from, pos + to.size()))
    text.replace(pos, from.size(), to);
}

}  // namespace

void runLabelCommand(const std::string& what, const std::string& command, const std::vector<SegmenterCamera>& cameras,
                     const std::vector<cv::Mat3b>& images, const fs::path& scratch_parent,
                     const std::function<void(const fs::path& out)>& read) {
  if (command.find("{in}") == std::string::npos || command.find("{out}") == std::string::npos)
    throw Error(what + " command \"" + command + "\" must contain {in} and {out}");
  const ScratchPath scratch(scratch_parent / (".segmenter-" + std::to_string(getpid())));
  const fs::path in = scratch.path() / "in", out = scratch.path() / "out";
  fs::create_directories(in);
  fs::create_directories(out);
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    fs::create_directories((in / cameras[k].name).parent_path());
    writeRgbImage(in / cameras[k].name, images[k]);
  }
  writeSegmenterCameras(in / "cameras.json", cameras);
  std::string line = command;
  replaceAll(line, "{in}", shellQuote(fs::absolute(in).string()));
  replaceAll(line, "{out}", shellQuote(fs::absolute(out).string()));
  Progress::message(what, "running on " + std::to_string(cameras.size()) + " images: " + line);
  const CommandOutcome outcome = runCommand(line);
  if (!outcome.succeeded) throw Error(what + " command failed (" + outcome.status + "): " + line);
  read(out);
}

std::vector<cv::Mat1b> runSegmenter(const std::string& command, const std::vector<SegmenterCamera>& cameras,
                                    const std::vector<cv::Mat3b>& images, int class_count,
                                    const fs::path& scratch_parent) {
  std::vector<cv::Mat1b> labels;
  runLabelCommand("segmenter", command, cameras, images, scratch_parent, [&](const fs::path& out) {
    for (const SegmenterCamera& camera : cameras) {
      const fs::path file = out / fs::path(camera.name).replace_extension(".png");
      if (!fs::exists(file)) throw fileError(file, "not written by the segmenter command");
      cv::Mat1b map = readSingleChannelImage(file, CV_8U);
      if (map.cols != camera.width || map.rows != camera.height)
        throw fileError(file, "is " + std::to_string(map.cols) + "x" + std::to_string(map.rows) + ", expected " +
                                  std::to_string(camera.width) + "x" + std::to_string(camera.height));
      double max_id = 0;
      cv::minMaxLoc(map, nullptr, &max_id);
      if (max_id >= class_count)
        throw fileError(file, "holds class id " + std::to_string(int(max_id)) + ", the class table has " +
                                  std::to_string(class_count) + " classes");
      labels.push_back(map);
    }
  });
  return labels;
}

}  // namespace aerial_lift
