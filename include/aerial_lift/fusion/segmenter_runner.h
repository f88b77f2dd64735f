#pragma once
// The aerial_lift side of the segmenter protocol (DESIGN.md §4): writes the images and
// cameras.json into a scratch folder IN, runs the user's command with {in} and {out} replaced,
// and reads back OUT/<stem>.png class maps, checking each one. The scratch folder is removed
// afterwards, whatever happens.

#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "aerial_lift/scene/segmenter_protocol.h"

namespace aerial_lift {

// The protocol itself: writes IN, runs the command and hands OUT to `read` before the scratch
// folder goes. `what` names the command in messages ("segmenter", "SAM"). Errors: a command
// without {in} or {out}, a failing command (its exit code).
void runLabelCommand(const std::string& what, const std::string& command, const std::vector<SegmenterCamera>& cameras,
                     const std::vector<cv::Mat3b>& images, const std::filesystem::path& scratch_parent,
                     const std::function<void(const std::filesystem::path& out)>& read);

// A segmenter's class maps. Errors: those of runLabelCommand, a missing or unreadable output, a
// map of the wrong size or with class ids outside 0..class_count-1.
std::vector<cv::Mat1b> runSegmenter(const std::string& command, const std::vector<SegmenterCamera>& cameras,
                                    const std::vector<cv::Mat3b>& images, int class_count,
                                    const std::filesystem::path& scratch_parent);

}  // namespace aerial_lift
