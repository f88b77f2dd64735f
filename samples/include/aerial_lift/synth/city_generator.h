#pragma once
// Generates the synthetic city of a preset from a seed: a rotated street grid that reaches well
// beyond the survey area (so oblique views see modelled city, not the void), blocks filled with
// one large building (rectangle, L, U or courtyard; flat roofs, some asphalt-grey, with rooftop
// structures; some stepped), terraces, detached houses with gable or hip roofs, parks and plazas,
// street and garden trees, and cars on the roads. The block under the survey centre always holds
// a large flat grey-roofed building, so the roof/ground confusion of the label-noise model occurs.

#include <cstdint>

#include "aerial_lift/synth/city.h"
#include "aerial_lift/synth/preset.h"

namespace aerial_lift {

City generateCity(const SynthPreset& preset, std::uint64_t seed);

}  // namespace aerial_lift
