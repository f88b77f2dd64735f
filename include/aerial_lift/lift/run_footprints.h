#pragma once
// Official building footprints as a property of a run (run.json "footprints": the source and its id
// field): read for the area the run covers, clipped to it (a footprint cut by the tile edge keeps
// the part with data), and given to the labelled points as building ids, one building per
// footprint (3DBAG's way). query and analyse apply them; analyse keeps their outlines.

#include <optional>
#include <string>

#include "aerial_lift/analytics/building_analysis.h"
#include "aerial_lift/analytics/footprint_assignment.h"
#include "aerial_lift/geometry/polygon.h"
#include "aerial_lift/ingest/footprint_reader.h"
#include "aerial_lift/pointcloud/point_chunk.h"

namespace aerial_lift {

class Run;
struct RunFrame;

struct FootprintSource {
  std::string source;    // anything OGR opens (see readFootprints)
  std::string id_field;  // the field whose value every building export carries (footprint_id)
};

// Records (or, with nullopt, forgets) the run's footprints; saves run.json.
void recordFootprints(Run& run, const std::optional<FootprintSource>& footprints);
std::optional<FootprintSource> recordedFootprints(const Run& run);

// The area the run covers in ENU: the tiles of a run from point files (run.json "coverage"), else
// the horizontal rectangle of the field box.
MultiPolygon runCoverage(const Run& run);
void recordCoverage(Run& run, const MultiPolygon& coverage);

struct AppliedFootprints {
  GivenFootprints given;            // by building id (1..n, in the order of the source)
  FootprintRead read;               // what the source held
  FootprintAssignment assignment;   // building points per footprint
  std::size_t clipped = 0;          // footprints cut by the edge of the coverage
  std::size_t outside = 0;          // footprints meeting the window but not the coverage: left out
};

// The footprints of the source over `coverage`'s extent (ENU; runCoverage()): what applyFootprints
// starts from, and a check of a source before it is recorded. Errors as readFootprints.
FootprintRead readRunFootprints(const FootprintSource& footprints, const MultiPolygon& coverage, const RunFrame& frame);

// Reads the footprints, clips them to `coverage` and replaces the building ids of `points` (which
// must carry classes) by theirs. Errors as readFootprints.
AppliedFootprints applyFootprints(const FootprintSource& footprints, const MultiPolygon& coverage, const RunFrame& frame,
                                  PointChunk& points);

}  // namespace aerial_lift
