#pragma once
// What places a run's results on the Earth and names their classes: the scene's georeference and
// class table, or, for a run made from point files, the copies it keeps in its own folder. Every
// stage after query (analyse, export) works from this, so that both kinds of run export alike.

#include "aerial_lift/geo/georeference.h"
#include "aerial_lift/scene/class_table.h"

namespace aerial_lift {

class Run;

struct RunFrame {
  Georeference georeference;
  ClassTable classes;
};

// Opens the run's scene (without reading its view files) or reads RUN/geo.json and RUN/classes.json.
RunFrame openRunFrame(const Run& run);
// Writes RUN/geo.json and RUN/classes.json of a run from point files.
void writeRunFrame(const Run& run, const RunFrame& frame);

}  // namespace aerial_lift
