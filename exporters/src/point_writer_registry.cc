#include "aerial_lift/exporters/point_writer_registry.h"

#include <algorithm>
#include <cctype>

#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/draco_point_writer.h"
#include "aerial_lift/exporters/las_writer.h"
#include "aerial_lift/exporters/ply_point_writer.h"

namespace aerial_lift {

std::vector<std::string> pointWriterFormats() { return {"las", "laz", "copc", "ply", "draco"}; }

std::unique_ptr<PointWriter> makePointWriter(const std::string& format) {
  std::string name = format;
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (name == "las") return std::make_unique<LasWriter>();
  if (name == "laz") return std::make_unique<LasWriter>(LasWriter::Compression::Laz);
  if (name == "copc") return std::make_unique<LasWriter>(LasWriter::Compression::Copc);
  if (name == "ply") return std::make_unique<PlyWriter>();
  if (name == "draco") return std::make_unique<DracoWriter>();
  std::string supported;
  for (const std::string& known : pointWriterFormats())
    supported += (supported.empty() ? "" : ", ") + known;
  throw Error("unsupported point format \"" + format + "\": supported are " + supported);
}

}  // namespace aerial_lift
