#pragma once
// The point writers by format name, as the export command names them.

#include <memory>
#include <string>
#include <vector>

#include "aerial_lift/exporters/point_writer.h"

namespace aerial_lift {

// "las", "laz", "copc" (LasWriter: uncompressed, LAZ, COPC), "ply" (PlyWriter) or "draco" (DracoWriter),
// case-insensitive. Anything else
// throws an Error naming the request and the supported formats.
std::unique_ptr<PointWriter> makePointWriter(const std::string& format);

// The names makePointWriter() accepts, in that order.
std::vector<std::string> pointWriterFormats();

}  // namespace aerial_lift
