// COLMAP's text model format (cameras.txt, images.txt, points3D.txt): reader and writer.

#include <cmath>
#include <cstdlib>
#include <type_traits>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/scene/colmap_model_io.h"

namespace aerial_lift {
namespace fs = std::filesystem;
namespace {

// Reads a text file line by line, tracking line numbers for error messages.
class LineReader {
 public:
  explicit LineReader(const fs::path& path) : path_(path), stream_(path) {
    requireReadableFile(path);
    if (!stream_) throw fileError(path, "cannot be opened for reading");
  }
  // Next line that is neither empty nor a comment.
  bool nextContentLine(std::string& line) {
    while (nextLine(line)) {
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      return true;
    }
    return false;
  }
  // The very next line (may be empty): the observation line of images.txt.
  bool nextLine(std::string& line) {
    if (!std::getline(stream_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  Error error(const std::string& problem) const {
    return fileError(path_, "line " + std::to_string(number_) + ": " + problem);
  }

 private:
  fs::path path_;
  std::ifstream stream_;
  int number_ = 0;
};

template <typename T>
T parseField(std::istringstream& fields, const LineReader& reader, const char* what) {
  T value{};
  if constexpr (std::is_floating_point_v<T>) {
    // strtod, unlike operator>>, reads "nan" and "inf", which validation then reports.
    std::string token;
    char* end = nullptr;
    if (fields >> token) value = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0') throw reader.error(std::string("expected ") + what);
  } else if (!(fields >> value)) {
    throw reader.error(std::string("expected ") + what);
  }
  return value;
}

void readCameras(const fs::path& path, SparseModel& model) {
  LineReader reader(path);
  std::string line;
  while (reader.nextContentLine(line)) {
    std::istringstream fields(line);
    Camera camera;
    camera.id = parseField<std::uint32_t>(fields, reader, "CAMERA_ID");
    const auto name = parseField<std::string>(fields, reader, "MODEL");
    const auto model_kind = cameraModelFromName(name);
    if (!model_kind)
      throw reader.error("camera model " + name +
                         (isKnownColmapModelName(name) ? " is not supported" : " is unknown") +
                         " (supported: SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV)");
    camera.model = *model_kind;
    camera.width = parseField<int>(fields, reader, "WIDTH");
    camera.height = parseField<int>(fields, reader, "HEIGHT");
    double p;
    while (fields >> p) camera.params.push_back(p);
    if (!fields.eof()) throw reader.error("unreadable camera parameter");
    if (!model.cameras.emplace(camera.id, camera).second)
      throw reader.error("camera " + std::to_string(camera.id) + " appears twice");
  }
}

void readImages(const fs::path& path, SparseModel& model) {
  LineReader reader(path);
  std::string line;
  while (reader.nextContentLine(line)) {
    std::istringstream fields(line);
    Image image;
    image.id = parseField<std::uint32_t>(fields, reader, "IMAGE_ID");
    double q[4], t[3];
    for (double& v : q) v = parseField<double>(fields, reader, "QW QX QY QZ");
    for (double& v : t) v = parseField<double>(fields, reader, "TX TY TZ");
    image.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    image.translation = Eigen::Vector3d(t[0], t[1], t[2]);
    image.camera_id = parseField<std::uint32_t>(fields, reader, "CAMERA_ID");
    fields >> std::ws;
    std::getline(fields, image.name);
    while (!image.name.empty() && std::isspace(static_cast<unsigned char>(image.name.back())))
      image.name.pop_back();
    if (image.name.empty()) throw reader.error("expected NAME");
    if (!reader.nextLine(line)) throw reader.error("missing the POINTS2D line of image " + image.name);
    std::istringstream points(line);
    double x, y;
    long long id;
    while (points >> x >> y >> id) {
      Observation observation;
      observation.xy = {x, y};
      observation.point3D_id = id < 0 ? kInvalidPoint3DId : static_cast<std::uint64_t>(id);
      image.observations.push_back(observation);
    }
    if (!(points >> std::ws).eof()) throw reader.error("unreadable POINTS2D entry");
    if (!model.images.emplace(image.id, image).second)
      throw reader.error("image " + std::to_string(image.id) + " appears twice");
  }
}

void readPoints(const fs::path& path, SparseModel& model) {
  LineReader reader(path);
  std::string line;
  while (reader.nextContentLine(line)) {
    std::istringstream fields(line);
    Point3D point;
    point.id = parseField<std::uint64_t>(fields, reader, "POINT3D_ID");
    for (int k = 0; k < 3; ++k) point.xyz[k] = parseField<double>(fields, reader, "X Y Z");
    for (int k = 0; k < 3; ++k) {
      const int c = parseField<int>(fields, reader, "R G B");
      if (c < 0 || c > 255) throw reader.error("colour value out of 0..255");
      point.color[k] = static_cast<std::uint8_t>(c);
    }
    point.error = parseField<double>(fields, reader, "ERROR");
    std::uint32_t image_id, index;
    while (fields >> image_id >> index) point.track.push_back({image_id, index});
    if (!(fields >> std::ws).eof()) throw reader.error("unreadable TRACK entry");
    if (!model.points.emplace(point.id, point).second)
      throw reader.error("point " + std::to_string(point.id) + " appears twice");
  }
}

std::string formatDouble(double value) {
  std::ostringstream s;
  s << std::setprecision(17) << value;
  return s.str();
}

}  // namespace

SparseModel readSparseModelText(const fs::path& folder) {
  SparseModel model;
  readCameras(folder / "cameras.txt", model);
  readImages(folder / "images.txt", model);
  readPoints(folder / "points3D.txt", model);
  validateSparseModel(model, folder, ColmapFormat::Text);
  return model;
}

void writeSparseModelText(const SparseModel& model, const fs::path& folder) {
  {
    AtomicFile file(folder / "cameras.txt");
    auto& out = file.stream();
    out << "# Camera list with one line of data per camera:\n"
        << "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
        << "# Number of cameras: " << model.cameras.size() << "\n";
    for (const auto& [id, camera] : model.cameras) {
      out << id << ' ' << cameraModelName(camera.model) << ' ' << camera.width << ' '
          << camera.height;
      for (double p : camera.params) out << ' ' << formatDouble(p);
      out << '\n';
    }
    file.commit();
  }
  {
    AtomicFile file(folder / "images.txt");
    auto& out = file.stream();
    out << "# Image list with two lines of data per image:\n"
        << "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
        << "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
        << "# Number of images: " << model.images.size() << "\n";
    for (const auto& [id, image] : model.images) {
      const auto& q = image.rotation;
      out << id << ' ' << formatDouble(q.w()) << ' ' << formatDouble(q.x()) << ' '
          << formatDouble(q.y()) << ' ' << formatDouble(q.z()) << ' '
          << formatDouble(image.translation.x()) << ' ' << formatDouble(image.translation.y())
          << ' ' << formatDouble(image.translation.z()) << ' ' << image.camera_id << ' '
          << image.name << '\n';
      bool first = true;
      for (const auto& o : image.observations) {
        out << (first ? "" : " ") << formatDouble(o.xy.x()) << ' ' << formatDouble(o.xy.y()) << ' ';
        if (o.point3D_id == kInvalidPoint3DId)
          out << -1;
        else
          out << o.point3D_id;
        first = false;
      }
      out << '\n';
    }
    file.commit();
  }
  {
    AtomicFile file(folder / "points3D.txt");
    auto& out = file.stream();
    out << "# 3D point list with one line of data per point:\n"
        << "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
        << "# Number of points: " << model.points.size() << "\n";
    for (const auto& [id, point] : model.points) {
      out << id << ' ' << formatDouble(point.xyz.x()) << ' ' << formatDouble(point.xyz.y()) << ' '
          << formatDouble(point.xyz.z()) << ' ' << int(point.color[0]) << ' ' << int(point.color[1])
          << ' ' << int(point.color[2]) << ' ' << formatDouble(point.error);
      for (const auto& t : point.track) out << ' ' << t.image_id << ' ' << t.point2D_index;
      out << '\n';
    }
    file.commit();
  }
}

}  // namespace aerial_lift
