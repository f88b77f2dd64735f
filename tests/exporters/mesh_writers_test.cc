// writeBuildingMeshes: PLY read back by PCL (double coordinates) and OpenMesh (closedness, the
// per-face surface property), OBJ by OpenMesh plus its groups, Draco by draco_decoder and npm
// draco3d; the folder is replaced atomically and an error keeps the previous one.
#include "aerial_lift/exporters/mesh_writers.h"

#include <gtest/gtest.h>
#include <pcl/PolygonMesh.h>
#include <pcl/console/print.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

#include "aerial_lift/geo/crs_transform.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "building_test_inventory.h"
#include "draco_checks.h"
#include "export_test_points.h"
#include "open_mesh_reading.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::errorOf;
using testing::folderEntries;
using Triangle = std::array<std::uint32_t, 3>;

constexpr double kMillimetre = 0.001;

// A triangle starting at its smallest index (the same cycle, whatever corner a reader starts at).
Triangle canonical(Triangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

int surfaceCode(SurfaceType type) {
  return type == SurfaceType::Ground ? 0 : type == SurfaceType::Wall ? 1 : 2;
}

// What each building's files must hold: its most detailed mesh, vertices converted and rounded
// to the millimetre.
struct ExpectedMesh {
  std::uint32_t id = 0;
  std::string lod;
  BuildingMesh mesh;
};

std::vector<ExpectedMesh> expectedMeshes(const BuildingInventory& inventory,
                                         const Georeference& georeference, const Crs& crs) {
  const CrsTransform transform(georeference, crs);
  std::vector<ExpectedMesh> meshes;
  for (const Building& building : inventory.buildings) {
    ExpectedMesh expected{building.id, building.lod22 ? "2.2" : "1.2",
                          building.lod22 ? *building.lod22 : building.lod12};
    for (Eigen::Vector3d& v : expected.mesh.vertices)
      v = (transform.fromEnu(v) * 1000.0).array().round().matrix() / 1000.0;
    meshes.push_back(std::move(expected));
  }
  return meshes;
}

// Closed and consistently oriented: every directed edge once, and its reverse once.
bool closedAndConsistent(const std::vector<Triangle>& triangles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    if (count != 1 || reverse == edges.end() || reverse->second != 1) return false;
  }
  return !triangles.empty();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) out.push_back(line);
  return out;
}

std::vector<std::string> expectedComments(const ExpectedMesh& expected, const Crs& crs) {
  return {"software aerial_lift " AERIAL_LIFT_VERSION,
          "crs " + crs.code(),
          "crs_name " + crs.name,
          "crs_wkt " + crs.wkt1,
          "building_id " + std::to_string(expected.id),
          "lod " + expected.lod,
          "surface 0 ground, 1 wall, 2 roof"};
}

class BuildingMeshes : public ::testing::Test {
 protected:
  BuildingMeshes()
      : georeference_(testing::shenzhenGeoreference()),
        inventory_(testing::testInventory(georeference_)),
        crs_(georeference_.defaultCrs()),
        context_{inventory_, georeference_, crs_, "run", {}, "aerial_lift " AERIAL_LIFT_VERSION},
        expected_(expectedMeshes(inventory_, georeference_, crs_)) {}

  std::filesystem::path file(const ExpectedMesh& expected, const std::string& extension) const {
    return dir_ / "meshes" / ("building_" + std::to_string(expected.id) + extension);
  }

  testing::TempDir dir_;
  Georeference georeference_;
  BuildingInventory inventory_;
  Crs crs_;
  BuildingExportContext context_;
  std::vector<ExpectedMesh> expected_;
};

TEST_F(BuildingMeshes, OneFileOfEachFormatPerBuilding) {
  EXPECT_EQ(writeBuildingMeshes(dir_ / "meshes", context_), 9u);
  EXPECT_EQ(folderEntries(dir_ / "meshes"),
            (std::vector<std::string>{"building_1.drc", "building_1.obj", "building_1.ply",
                                      "building_2.drc", "building_2.obj", "building_2.ply",
                                      "building_3.drc", "building_3.obj", "building_3.ply"}));
  EXPECT_EQ(folderEntries(dir_.path()), std::vector<std::string>{"meshes"});
  ASSERT_EQ(expected_.size(), 3u);
  EXPECT_EQ(expected_[2].lod, "2.2");
  EXPECT_EQ(expected_[2].mesh.triangles.size(), 16u);
}

TEST_F(BuildingMeshes, PlyReadByPclAndOpenMeshIsClosedWithItsSurfaces) {
  writeBuildingMeshes(dir_ / "meshes", context_);
  for (const ExpectedMesh& expected : expected_) {
    SCOPED_TRACE("building " + std::to_string(expected.id));
    const BuildingMesh& mesh = expected.mesh;
    ASSERT_TRUE(closedAndConsistent(mesh.triangles));

    PlyReader header(file(expected, ".ply"));
    EXPECT_EQ(header.comments(), expectedComments(expected, crs_));
    ASSERT_EQ(header.elements().size(), 2u);
    EXPECT_EQ(header.elements()[1].name, "face");
    EXPECT_EQ(header.elements()[1].count, mesh.triangles.size());
    EXPECT_EQ(header.elements()[1].properties[1].name, "surface");
    EXPECT_EQ(header.elements()[1].properties[1].type, PlyScalar::UInt8);

    // PCL reads the faces' vertex lists and says it skips their "surface" property; quiet that.
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
    pcl::PolygonMesh pcl_mesh;
    ASSERT_EQ(pcl::io::loadPLYFile(file(expected, ".ply").string(), pcl_mesh), 0);
    const pcl::PCLPointCloud2& cloud = pcl_mesh.cloud;
    ASSERT_EQ(cloud.width * cloud.height, mesh.vertices.size());
    ASSERT_GE(cloud.fields.size(), 3u);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(cloud.fields[a].name, std::string(1, "xyz"[a]));
      ASSERT_EQ(cloud.fields[a].datatype, pcl::PCLPointField::FLOAT64);
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      for (int a = 0; a < 3; ++a) {
        double value;
        std::memcpy(&value, cloud.data.data() + v * cloud.point_step + cloud.fields[a].offset,
                    sizeof value);
        ASSERT_NEAR(value, mesh.vertices[v][a], 1e-9);
      }
    ASSERT_EQ(pcl_mesh.polygons.size(), mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      ASSERT_EQ(pcl_mesh.polygons[t].vertices,
                pcl::Indices(mesh.triangles[t].begin(), mesh.triangles[t].end()));

    const testing::OpenMeshReading open_mesh = testing::readWithOpenMesh(file(expected, ".ply"));
    ASSERT_TRUE(open_mesh.read);
    EXPECT_EQ(open_mesh.vertices, mesh.vertices.size());
    EXPECT_TRUE(open_mesh.closed);
    ASSERT_EQ(open_mesh.faces.size(), mesh.triangles.size());
    ASSERT_EQ(open_mesh.surfaces.size(), mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      EXPECT_EQ(open_mesh.faces[t], canonical(mesh.triangles[t]));
      EXPECT_EQ(open_mesh.surfaces[t], surfaceCode(mesh.surfaces[t]));
    }
  }
}

TEST_F(BuildingMeshes, ObjReadByOpenMeshIsClosedAndGroupsItsFacesBySurface) {
  writeBuildingMeshes(dir_ / "meshes", context_);
  for (const ExpectedMesh& expected : expected_) {
    SCOPED_TRACE("building " + std::to_string(expected.id));
    const BuildingMesh& mesh = expected.mesh;
    const testing::OpenMeshReading open_mesh = testing::readWithOpenMesh(file(expected, ".obj"));
    ASSERT_TRUE(open_mesh.read);
    EXPECT_EQ(open_mesh.vertices, mesh.vertices.size());
    EXPECT_TRUE(open_mesh.closed);
    // The file lists the faces by surface type: the same faces, in another order.
    std::multiset<Triangle> expected_faces;
    for (const Triangle& t : mesh.triangles) expected_faces.insert(canonical(t));
    EXPECT_EQ(std::multiset<Triangle>(open_mesh.faces.begin(), open_mesh.faces.end()),
              expected_faces);

    std::vector<std::string> comments;
    std::vector<Eigen::Vector3d> vertices;
    std::map<std::string, std::set<Triangle>> groups;
    std::vector<std::string> group_order;
    std::string object;
    for (const std::string& line : lines(testing::readFile(file(expected, ".obj")))) {
      std::istringstream words(line);
      std::string tag;
      words >> tag;
      if (tag == "#") {
        comments.push_back(line.substr(2));
      } else if (tag == "o") {
        words >> object;
      } else if (tag == "v") {
        Eigen::Vector3d v;
        words >> v.x() >> v.y() >> v.z();
        vertices.push_back(v);
      } else if (tag == "g") {
        std::string name;
        words >> name;
        group_order.push_back(name);
      } else if (tag == "f") {
        Triangle t;
        words >> t[0] >> t[1] >> t[2];
        ASSERT_FALSE(group_order.empty());
        groups[group_order.back()].insert({t[0] - 1, t[1] - 1, t[2] - 1});
      }
    }
    EXPECT_EQ(comments, expectedComments(expected, crs_));
    EXPECT_EQ(object, "building_" + std::to_string(expected.id));
    ASSERT_EQ(vertices.size(), mesh.vertices.size());
    for (std::size_t v = 0; v < vertices.size(); ++v)
      ASSERT_LT((vertices[v] - mesh.vertices[v]).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_EQ(group_order, (std::vector<std::string>{"ground", "wall", "roof"}));
    std::map<std::string, std::set<Triangle>> expected_groups;
    const char* const names[] = {"ground", "wall", "roof"};
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      expected_groups[names[surfaceCode(mesh.surfaces[t])]].insert(mesh.triangles[t]);
    EXPECT_EQ(groups, expected_groups);
  }
}

TEST_F(BuildingMeshes, DracoDecodedByDracoDecoderAndDraco3dKeepsPositionsSurfacesAndClosedness) {
  writeBuildingMeshes(dir_ / "meshes", context_);
  for (const ExpectedMesh& expected : expected_) {
    SCOPED_TRACE("building " + std::to_string(expected.id));
    const BuildingMesh& mesh = expected.mesh;
    const nlohmann::json decoded = testing::dracoJsCheck(file(expected, ".drc"));
    EXPECT_EQ(decoded["geometryType"], "mesh");
    ASSERT_EQ(decoded["numFaces"], mesh.triangles.size());
    const auto& m = decoded["metadata"];
    const Eigen::Vector3d origin(m["origin_x"]["double"], m["origin_y"]["double"],
                                 m["origin_z"]["double"]);
    Eigen::AlignedBox3d bounds;
    for (const auto& v : mesh.vertices) bounds.extend(v);
    EXPECT_EQ(origin, Eigen::Vector3d(bounds.min().array().floor()));
    EXPECT_EQ(m["crs"]["string"], "EPSG:32649");
    EXPECT_EQ(m["crs_wkt"]["string"], crs_.wkt1);
    EXPECT_EQ(m["building_id"]["int"], expected.id);
    EXPECT_EQ(m["lod"]["string"], expected.lod);
    EXPECT_EQ(m["software"]["string"], "aerial_lift " AERIAL_LIFT_VERSION);
    EXPECT_LT(m["position_max_error_m"]["double"].get<double>(), kMillimetre);

    // Positions within a millimetre once the origin is added back; each decoded point is one of
    // our vertices (a vertex shared by faces of different surfaces becomes one point per type).
    const nlohmann::json position = testing::dracoAttribute(decoded, "POSITION");
    std::vector<Eigen::Vector3d> positions;
    for (const auto& value : position["values"])
      positions.push_back(origin + Eigen::Vector3d(value[0], value[1], value[2]));
    const std::vector<long> vertex_of = testing::matchPoints(mesh.vertices, positions, kMillimetre);
    EXPECT_EQ(std::set<long>(vertex_of.begin(), vertex_of.end()).size(), mesh.vertices.size());
    const nlohmann::json surface = testing::dracoAttribute(decoded, "GENERIC", "surface");
    EXPECT_EQ(surface["dataType"], "DT_UINT8");
    EXPECT_EQ(surface["metadata"]["values"]["string"], "0 ground, 1 wall, 2 roof");
    std::set<std::pair<Triangle, int>> faces, expected_faces;
    std::vector<Triangle> welded;
    for (const auto& face : decoded["faces"]) {
      Triangle t;
      for (int k = 0; k < 3; ++k)
        t[k] = static_cast<std::uint32_t>(vertex_of.at(face[k].get<std::size_t>()));
      const int code = surface["values"][face[0].get<std::size_t>()][0];
      for (int k = 1; k < 3; ++k) ASSERT_EQ(surface["values"][face[k].get<std::size_t>()][0], code);
      welded.push_back(t);
      faces.insert({canonical(t), code});
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      expected_faces.insert({canonical(mesh.triangles[t]), surfaceCode(mesh.surfaces[t])});
    EXPECT_EQ(faces, expected_faces);
    EXPECT_TRUE(closedAndConsistent(welded));

    testing::dracoDecodeToPly(file(expected, ".drc"), dir_ / "decoded.ply");
    PlyReader reader(dir_ / "decoded.ply");
    ASSERT_EQ(reader.elements().size(), 2u);
    EXPECT_EQ(reader.elements()[1].count, mesh.triangles.size());
    PointChunk points;
    ASSERT_TRUE(reader.read(1000, points));
    for (Eigen::Vector3d& p : points.positions) p += origin;
    for (long match : testing::matchPoints(mesh.vertices, points.positions, kMillimetre))
      EXPECT_GE(match, 0);
  }
}

TEST_F(BuildingMeshes, LocalEnuMeshesKeepTheEnuCoordinates) {
  const Crs enu = georeference_.resolveCrs("enu");
  const BuildingExportContext context{inventory_, georeference_, enu, "run", {}, ""};
  MeshFormats ply_only;
  ply_only.obj = ply_only.draco = false;
  EXPECT_EQ(writeBuildingMeshes(dir_ / "meshes", context, ply_only), 3u);
  PlyReader reader(dir_ / "meshes" / "building_1.ply");
  EXPECT_EQ(reader.comments()[1], "crs ENU");
  PointChunk points;
  ASSERT_TRUE(reader.read(100, points));
  EXPECT_EQ(points.positions, inventory_.buildings[0].lod12.vertices);
}

TEST_F(BuildingMeshes, TheFolderIsReplacedWholeAndAnErrorKeepsThePreviousOne) {
  MeshFormats obj_only;
  obj_only.ply = obj_only.draco = false;
  EXPECT_EQ(writeBuildingMeshes(dir_ / "meshes", context_, obj_only), 3u);
  EXPECT_EQ(folderEntries(dir_ / "meshes"),
            (std::vector<std::string>{"building_1.obj", "building_2.obj", "building_3.obj"}));
  MeshFormats drc_only;
  drc_only.ply = drc_only.obj = false;
  EXPECT_EQ(writeBuildingMeshes(dir_ / "meshes", context_, drc_only), 3u);
  EXPECT_EQ(folderEntries(dir_ / "meshes"),
            (std::vector<std::string>{"building_1.drc", "building_2.drc", "building_3.drc"}));

  BuildingInventory broken = inventory_;
  broken.buildings[1].lod12.triangles[0][2] = 999;
  const BuildingExportContext bad{broken, georeference_, crs_, "run", {}, ""};
  const std::string message = errorOf([&] { writeBuildingMeshes(dir_ / "meshes", bad); });
  EXPECT_EQ(
      message.rfind(
          (dir_ / "meshes").string() + ": building 2: lod12 triangle 0 refers to vertex 999", 0),
      0u)
      << message;
  EXPECT_EQ(errorOf([&] {
              writeBuildingMeshes(dir_ / "meshes", context_, MeshFormats{false, false, false});
            }),
            (dir_ / "meshes").string() + ": no mesh format chosen (ply, obj, drc)");
  EXPECT_EQ(errorOf([&] { writeBuildingMeshes(dir_ / "missing" / "meshes", context_); }),
            (dir_ / "missing" / "meshes").string() + ": cannot be written: folder " +
                (dir_ / "missing").string() + " does not exist");
  EXPECT_EQ(folderEntries(dir_ / "meshes"),
            (std::vector<std::string>{"building_1.drc", "building_2.drc", "building_3.drc"}));
  EXPECT_EQ(folderEntries(dir_.path()), std::vector<std::string>{"meshes"});
}

}  // namespace
}  // namespace aerial_lift
