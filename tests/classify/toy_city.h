#pragma once
// Test helper: a small city block as an aerial cloud sees it, with the class of every point —
// sloping ground, flat-roofed box buildings (roofs and walls), round tree crowns on trunks, and
// car-sized boxes on the ground — for the point classifier's tests.

#include <cstdint>

#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift::testing {

// Classes are the default table's ids (1 building, 2 ground, 3 car, 4 tree); colours are set
// (grey roofs, green-brown ground, green crowns, red cars) unless `colours` is false.
PointChunk toyCity(std::uint64_t seed, bool colours = true);

}  // namespace aerial_lift::testing
