#pragma once
// The user's own models run on the survey photos themselves, through the segmenter command protocol
// (DESIGN.md §4), so that a real scene gets the 2-D labels the method lifts: a semantic segmenter
// (e.g. Mask2Former) writes OUT/<stem>.png class maps, kept as SCENE/labels/semantic/<stem>.png; SAM
// (its automatic mask generator) writes OUT/<stem>.png 16-bit instance ids or OUT/<stem>.json, the
// generator's list of COCO-RLE masks, kept as SCENE/labels/sam/. cameras.json gives each photo as a
// pinhole (fx, fy, cx, cy of its camera; lens distortion is not removed: the labels are of the
// photo's own pixels). Photos go in batches; each output is checked before anything is kept, and the
// folder appears only once complete.

#include <cstddef>
#include <string>

namespace aerial_lift {

class Scene;

// Return the number of photos labelled. Errors as runLabelCommand, and a missing, unreadable or
// wrongly sized output, naming it.
std::size_t labelPhotosWithSegmenter(const Scene& scene, const std::string& command, std::size_t batch = 64);
std::size_t labelPhotosWithSam(const Scene& scene, const std::string& command, std::size_t batch = 64);

}  // namespace aerial_lift
