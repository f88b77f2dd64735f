#pragma once
// The synthetic city (ENU metres, ground near z = 0): a street grid with roads, pavements and
// block surfaces, buildings as extruded orthogonal footprints (rectangles, L, U, courtyards) with
// flat, stepped, gable or hip roofs and rooftop structures, trees and cars. gt/city.json stores it
// completely, so the meshes (and the ground truth traced from them) can be rebuilt exactly.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace aerial_lift {

// What a ray hit; the ground zones come from the street grid, the others from the meshes.
enum class SurfaceKind : std::uint8_t {
  None = 0,  // sky
  Ground,    // the terrain mesh before its zone is looked up
  Road,
  Pavement,
  Grass,
  Plaza,
  Roof,
  Wall,
  RoofStructure,
  TreeCrown,
  TreeTrunk,
  CarBody,
  CarWindow,
};

enum class RoofShape : std::uint8_t { Flat, Gable, Hip };

std::string roofShapeName(RoofShape shape);

// A box on a flat roof (stair or AC housing), in the building's local frame.
struct RooftopStructure {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size = Eigen::Vector2d::Ones();
  double base_z = 0.0;
  double top_z = 0.0;
};

// A building: an orthogonal footprint given as cells of a local grid (breakpoints xs × ys, each
// cell inside or not, with its own roof height), rotated by `angle` and placed at `origin`.
struct CityBuilding {
  std::uint32_t id = 0;  // 1..65535, the id of gt/instance maps
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double angle = 0.0;                // local x axis = (cos angle, sin angle) in ENU
  std::vector<double> xs, ys;        // strictly increasing breakpoints of the local grid
  std::vector<std::uint8_t> inside;  // cell (i, j) at j·nx + i: 1 inside the footprint
  std::vector<double> roof_z;        // per cell: flat roof height, or eave height of a pitched roof
  RoofShape roof_shape = RoofShape::Flat;  // Gable and Hip only on single-cell footprints
  bool ridge_along_x = true;
  double ridge_z = 0.0;              // Gable / Hip
  double ground_z = 0.0;             // lowest terrain height along the outline
  double base_z = 0.0;               // walls start here, below the terrain
  bool grey_roof = false;            // flat roof with the albedo range of asphalt
  Eigen::Vector3f roof_albedo = Eigen::Vector3f::Constant(0.5f);
  Eigen::Vector3f wall_albedo = Eigen::Vector3f::Constant(0.5f);
  std::vector<RooftopStructure> structures;

  int nx() const { return static_cast<int>(xs.size()) - 1; }
  int ny() const { return static_cast<int>(ys.size()) - 1; }
  bool cellInside(int i, int j) const;
  double cellRoofZ(int i, int j) const { return roof_z[static_cast<std::size_t>(j * nx() + i)]; }

  Eigen::Vector2d toWorld(const Eigen::Vector2d& local) const;
  Eigen::Vector2d toLocal(const Eigen::Vector2d& world) const;
  bool containsLocal(const Eigen::Vector2d& local) const;
  // Index of the cell holding a local point, or -1 outside the footprint.
  int cellAt(const Eigen::Vector2d& local) const;

  // Outline in ENU xy: the outer ring counter-clockwise first, then the holes clockwise; rings are
  // not closed (the first vertex is not repeated).
  std::vector<std::vector<Eigen::Vector2d>> footprintRings() const;
  double footprintArea() const;
  // Distance from a local point inside the footprint to the nearest outline edge.
  double distanceToOutline(const Eigen::Vector2d& local) const;
  // True 3-D area of the roof surfaces (slanted faces count their slope).
  double roofArea() const;
  double roofZMax() const;  // including rooftop structures
  double eaveZ() const;     // lowest roof edge
  double volume() const;    // above ground_z, including rooftop structures
  // "flat", "slanted" (gable, hip) or "multiple" (flat parts at several heights).
  std::string roofType() const;
};

struct Tree {
  std::uint32_t id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double ground_z = 0.0;
  double trunk_radius = 0.25;
  double crown_center_z = 6.0;  // absolute
  Eigen::Vector3d crown_radii = Eigen::Vector3d::Constant(3.0);
  Eigen::Vector3f albedo = Eigen::Vector3f(0.1f, 0.25f, 0.08f);
};

struct Car {
  std::uint32_t id = 0;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double heading = 0.0;  // direction of the long axis, radians from east
  double length = 4.5, width = 1.8, body_height = 0.9, cabin_height = 0.55, cabin_length = 2.4;
  double ground_z = 0.0;
  Eigen::Vector3f color = Eigen::Vector3f::Constant(0.5f);
};

// The terrain: a plane through the ENU origin with a gentle slope.
struct Terrain {
  double slope_x = 0.0, slope_y = 0.0;  // dz/dx, dz/dy
  double half_extent = 3000.0;          // the plane spans ±half_extent metres
  double height(double x, double y) const { return slope_x * x + slope_y * y; }
};

// Streets on a grid rotated by `angle` about `origin`: roads along v at u = road_u[k] (width
// road_u_width[k]) and roads along u at v = road_v[k]; every road is bordered by a pavement.
struct StreetGrid {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double angle = 0.0;
  std::vector<double> road_u, road_u_width, road_v, road_v_width;
  double pavement_width = 3.0;
  // Surface of each block between roads, (nu + 1)·(nv + 1) entries at j·(nu + 1) + i; blocks
  // outside the outermost roads are countryside (Grass).
  std::vector<SurfaceKind> block_surface;

  Eigen::Vector2d toGrid(const Eigen::Vector2d& enu) const;
  Eigen::Vector2d toEnu(const Eigen::Vector2d& grid) const;
};

// What the terrain is at one point, with the road geometry the markings need.
struct GroundPoint {
  SurfaceKind surface = SurfaceKind::Grass;
  double across = 0.0;       // Road: signed distance from the centre line
  double along = 0.0;        // Road: coordinate along the road
  double half_width = 0.0;   // Road: half the carriageway width
  double to_junction = 0.0;  // Road: distance to the edge of the nearest crossing road (< 0 inside)
  Eigen::Vector2d grid = Eigen::Vector2d::Zero();  // position in the street-grid frame
};

struct Sun {
  double azimuth_deg = 135.0;  // clockwise from north
  double elevation_deg = 50.0;
  Eigen::Vector3d direction() const;  // unit vector towards the sun, ENU
};

struct City {
  std::string preset;
  std::uint64_t seed = 0;
  double texture_detail = 1.0;  // shortest texture wavelength, metres (≈ 2.5 nadir pixels)
  Terrain terrain;
  StreetGrid streets;
  Sun sun;
  Eigen::Vector2d survey_min = Eigen::Vector2d::Zero(), survey_max = Eigen::Vector2d::Zero();
  std::vector<CityBuilding> buildings;  // buildings[k].id == k + 1
  std::vector<Tree> trees;          // trees[k].id == k + 1
  std::vector<Car> cars;            // cars[k].id == k + 1

  GroundPoint groundAt(double x, double y) const;
  const CityBuilding* building(std::uint32_t id) const;
};

}  // namespace aerial_lift
