#include "aerial_lift/geo/crs_transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "external_tools.h"

namespace aerial_lift {
namespace {

using testing::numbersIn;
using testing::runTool;

// Points of a city-scale scene: up to 2 km from the origin and 300 m up.
const std::vector<Eigen::Vector3d> kEnuPoints = {{0, 0, 0},        {2000, -1500, 300},
                                                 {-2000, 2000, 0}, {1234.5, 678.9, 45.6},
                                                 {0, 0, 300},      {-1999.9, -2000.1, -25}};

std::string utmProjString(const Crs& crs) {
  return "+proj=utm +zone=" + std::to_string(crs.zone) + (crs.north ? "" : " +south") +
         " +ellps=WGS84";
}

std::string formatted(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

std::vector<Eigen::Vector3d> firstThreeOfEachLine(const std::string& output) {
  std::vector<Eigen::Vector3d> points;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    const std::vector<double> numbers = numbersIn(line);
    if (numbers.size() >= 3) points.emplace_back(numbers[0], numbers[1], numbers[2]);
  }
  return points;
}

// PROJ on its own, ENU to UTM: inverse topocentric (ENU → geocentric), inverse cartesian
// (→ geodetic), UTM of the target zone.
std::vector<Eigen::Vector3d> cctEnuToUtm(const GeodeticPoint& origin, const Crs& target,
                                         const std::vector<Eigen::Vector3d>& enu) {
  std::string input;
  for (const auto& p : enu)
    input += formatted(p.x()) + " " + formatted(p.y()) + " " + formatted(p.z()) + "\n";
  const std::string pipeline =
      "+proj=pipeline +step +inv +proj=topocentric +ellps=WGS84 +lat_0=" + formatted(origin.lat) +
      " +lon_0=" + formatted(origin.lon) + " +h_0=" + formatted(origin.height) +
      " +step +inv +proj=cart +ellps=WGS84 +step " + utmProjString(target);
  return firstThreeOfEachLine(runTool("cct", "proj-bin", "-d 6 " + pipeline, input));
}

// PROJ's cs2cs, geodetic to UTM. EPSG:4326 takes latitude first (PROJ >= 6 follows the EPSG axis
// order), so the input lines are "lat lon height".
std::vector<Eigen::Vector3d> cs2csGeodeticToUtm(const std::vector<GeodeticPoint>& points,
                                                const Crs& target) {
  std::string input;
  for (const auto& p : points)
    input += formatted(p.lat) + " " + formatted(p.lon) + " " + formatted(p.height) + "\n";
  return firstThreeOfEachLine(
      runTool("cs2cs", "proj-bin", "-f %.6f EPSG:4326 " + target.code(), input));
}

void expectMatchesCct(const Georeference& georeference, const Crs& target) {
  const CrsTransform transform(georeference, target);
  const auto expected = cctEnuToUtm(georeference.origin(), target, kEnuPoints);
  ASSERT_EQ(expected.size(), kEnuPoints.size());
  for (size_t i = 0; i < kEnuPoints.size(); ++i) {
    const Eigen::Vector3d ours = transform.fromEnu(kEnuPoints[i]);
    EXPECT_LT((ours - expected[i]).cwiseAbs().maxCoeff(), 1e-3)
        << target.code() << " point " << i << ": ours " << ours.transpose() << ", PROJ "
        << expected[i].transpose();
  }
}

Georeference shenzhen() { return Georeference::atOrigin(22.5431, 113.9366, 0.0); }
Georeference sydney() { return Georeference::atOrigin(-33.8688, 151.2093, 30.0); }

TEST(CrsTransform, MatchesProjInTheOriginsZone) {
  ASSERT_EQ(shenzhen().defaultCrs().epsg, 32649);  // 113.9366°E lies west of 114°E
  expectMatchesCct(shenzhen(), shenzhen().defaultCrs());
}

TEST(CrsTransform, MatchesProjInTheSouthernHemisphere) {
  ASSERT_EQ(sydney().defaultCrs().epsg, 32756);
  expectMatchesCct(sydney(), sydney().defaultCrs());
}

TEST(CrsTransform, MatchesProjInAForcedNeighbouringZone) {
  const auto georeference =
      Georeference::fromJson({{"origin", {{"lat", 22.5431}, {"lon", 113.9366}, {"height", 0.0}}},
                              {"model_to_enu",
                               {{"scale", 1.0},
                                {"rotation", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                                {"translation", {0, 0, 0}}}},
                              {"crs", "EPSG:32650"}},
                             "geo.json");
  ASSERT_EQ(georeference.defaultCrs().zone, 50);
  expectMatchesCct(georeference, georeference.defaultCrs());
  // West of zone 50's central meridian (117°E) by about 315 km.
  EXPECT_LT(CrsTransform(georeference, georeference.defaultCrs()).fromEnu({0, 0, 0}).x(), 200000);
}

TEST(CrsTransform, UtmOfOurGeodeticPositionsMatchesCs2cs) {
  for (const auto& georeference : {shenzhen(), sydney()}) {
    const CrsTransform transform(georeference, georeference.defaultCrs());
    std::vector<GeodeticPoint> geodetic;
    for (const auto& p : kEnuPoints) geodetic.push_back(transform.enuToGeodetic(p));
    const auto expected = cs2csGeodeticToUtm(geodetic, transform.target());
    ASSERT_EQ(expected.size(), kEnuPoints.size());
    for (size_t i = 0; i < kEnuPoints.size(); ++i)
      EXPECT_LT((transform.fromEnu(kEnuPoints[i]) - expected[i]).cwiseAbs().maxCoeff(), 1e-3)
          << transform.target().code() << " point " << i;
  }
}

TEST(CrsTransform, RoundTripsBelowAMicrometre) {
  const Georeference equator = Georeference::atOrigin(-1, 3, 0);
  const std::vector<std::pair<Georeference, std::string>> cases = {
      {shenzhen(), ""},         {shenzhen(), "EPSG:32650"}, {sydney(), ""},
      {sydney(), "EPSG:32755"}, {equator, "EPSG:32631"},    {equator, "EPSG:32731"}};
  for (const auto& [georeference, request] : cases) {
    const CrsTransform transform(georeference, georeference.resolveCrs(request));
    for (const auto& p : kEnuPoints)
      EXPECT_LT((transform.toEnu(transform.fromEnu(p)) - p).norm(), 1e-6)
          << transform.target().code() << " " << p.transpose();
  }
}

// GeoConvert's documented examples: "echo -1 3 | GeoConvert -u" prints "31s 500000 9889470" and
// with "-z 31n" (the northern hemisphere forced) "31n 500000 -110530".
TEST(CrsTransform, MatchesThePublishedGeoConvertExample) {
  const Georeference georeference = Georeference::atOrigin(-1, 3, 0);
  const Eigen::Vector3d south =
      CrsTransform(georeference, georeference.defaultCrs()).fromEnu({0, 0, 0});
  EXPECT_EQ(georeference.defaultCrs().epsg, 32731);
  EXPECT_NEAR(south.x(), 500000, 0.5);
  EXPECT_NEAR(south.y(), 9889470, 0.5);
  const Eigen::Vector3d north =
      CrsTransform(georeference, georeference.resolveCrs("EPSG:32631")).fromEnu({0, 0, 0});
  EXPECT_NEAR(north.x(), 500000, 0.5);
  EXPECT_NEAR(north.y(), -110530, 0.5);
}

TEST(CrsTransform, BatchConvertsEveryPointLikeOneByOne) {
  const CrsTransform transform(shenzhen(), shenzhen().defaultCrs());
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 20000; ++i)
    points.emplace_back(-2000.0 + (i % 200) * 20.0, -2000.0 + (i / 200) * 40.0, (i % 7) * 50.0);
  std::vector<Eigen::Vector3d> converted = points;
  transform.fromEnu(converted);
  for (size_t i = 0; i < points.size(); ++i)
    ASSERT_EQ(converted[i], transform.fromEnu(points[i])) << "point " << i;
  // Not one offset for all: a shift of 4 km east moves the northing too (grid convergence).
  EXPECT_GT(std::abs((converted[199] - converted[0]).y()), 50.0);
}

TEST(CrsTransform, EnuTargetIsTheIdentity) {
  const Georeference georeference = shenzhen();
  const CrsTransform transform(georeference, georeference.resolveCrs("enu"));
  const Eigen::Vector3d p(1234.5, -678.25, 90.125);
  EXPECT_EQ(transform.fromEnu(p), p);
  EXPECT_EQ(transform.toEnu(p), p);
  std::vector<Eigen::Vector3d> batch = {p, -p};
  transform.fromEnu(batch);
  EXPECT_EQ(batch[1], -p);
  EXPECT_EQ(transform.gridConvergenceDeg(p), 0.0);
  EXPECT_EQ(transform.scaleFactor(p), 1.0);
}

TEST(CrsTransform, PointsFarOutsideTheTargetZoneAreErrors) {
  const CrsTransform transform(shenzhen(), shenzhen().resolveCrs("EPSG:32601"));
  try {
    transform.fromEnu({0, 0, 0});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("in EPSG:32601"), std::string::npos) << e.what();
  }
}

TEST(CrsTransform, RejectsATargetWithoutAUtmZone) {
  Crs broken = utmCrs(50, true);
  broken.zone = 0;  // GeographicLib would read zone 0 as polar stereographic
  EXPECT_THROW(CrsTransform(shenzhen(), broken), Error);
}

struct ProjFactors {
  double convergence_deg, scale;
};

// `proj -V` (PROJ's own factors) at each "lon lat" position.
std::vector<ProjFactors> projFactors(const Crs& target, const std::vector<GeodeticPoint>& points) {
  std::string input;
  for (const auto& p : points) input += formatted(p.lon) + " " + formatted(p.lat) + "\n";
  std::istringstream lines(runTool("proj", "proj-bin", "-V " + utmProjString(target), input));
  std::vector<ProjFactors> factors;
  for (std::string line; std::getline(lines, line);) {
    const std::vector<double> numbers = numbersIn(line.substr(line.find(':') + 1));
    if (line.rfind("Parallel scale (k)", 0) == 0 && !numbers.empty())
      factors.push_back({0.0, numbers.front()});
    // "Convergence : -1d10'31.487" [ -1.17541312 ]": decimal degrees in the brackets.
    if (line.rfind("Convergence", 0) == 0 && !factors.empty() && numbers.size() >= 1)
      factors.back().convergence_deg = numbers.back();
  }
  return factors;
}

TEST(CrsTransform, ConvergenceAndScaleFactorMatchProj) {
  const std::vector<std::pair<Georeference, std::string>> cases = {
      {shenzhen(), ""}, {shenzhen(), "EPSG:32650"}, {sydney(), ""}};
  for (const auto& [georeference, request] : cases) {
    const CrsTransform transform(georeference, georeference.resolveCrs(request));
    std::vector<GeodeticPoint> geodetic;
    for (const auto& p : kEnuPoints) geodetic.push_back(transform.enuToGeodetic(p));
    const auto expected = projFactors(transform.target(), geodetic);
    ASSERT_EQ(expected.size(), kEnuPoints.size());
    for (size_t i = 0; i < kEnuPoints.size(); ++i) {
      EXPECT_NEAR(transform.gridConvergenceDeg(kEnuPoints[i]), expected[i].convergence_deg, 2e-8)
          << transform.target().code() << " point " << i;
      EXPECT_NEAR(transform.scaleFactor(kEnuPoints[i]), expected[i].scale, 1e-8)
          << transform.target().code() << " point " << i;
    }
  }
  // Signs: east of zone 49's meridian (111°E) the convergence is positive, west of zone 50's
  // (117°E) negative; about (lon - lon0)·sin(lat).
  EXPECT_NEAR(CrsTransform(shenzhen(), shenzhen().defaultCrs()).gridConvergenceDeg({0, 0, 0}),
              2.9366 * std::sin(22.5431 * M_PI / 180), 0.01);
  EXPECT_NEAR(
      CrsTransform(shenzhen(), shenzhen().resolveCrs("EPSG:32650")).gridConvergenceDeg({0, 0, 0}),
      -3.0634 * std::sin(22.5431 * M_PI / 180), 0.01);
}

}  // namespace
}  // namespace aerial_lift

namespace aerial_lift {
namespace {

// The centre of Delft (the AHN3 tile of ../shared/data/real/delft), its ENU frame at NAP 0.
Georeference delft() { return Georeference::atOrigin(52.0115, 4.3680, 0.0); }

// cs2cs from WGS 84 geodetic ("lat lon h") to `target` (an EPSG code, or "EPSG:h+v").
std::vector<Eigen::Vector3d> cs2csFromGeodetic(const std::vector<GeodeticPoint>& points, const std::string& target) {
  std::string input;
  for (const auto& p : points) input += formatted(p.lat) + " " + formatted(p.lon) + " " + formatted(p.height) + "\n";
  return firstThreeOfEachLine(runTool("cs2cs", "proj-bin", "-f %.6f EPSG:4979 " + target, input));
}

TEST(CrsTransform, NationalGridMatchesCs2cs) {
  // RD New alone (EPSG:28992): Amersfoort datum, oblique stereographic; heights stay ellipsoidal.
  const Georeference georeference = delft();
  const CrsTransform transform(georeference, georeference.resolveCrs("EPSG:28992"));
  std::vector<GeodeticPoint> geodetic;
  for (const auto& p : kEnuPoints) geodetic.push_back(transform.enuToGeodetic(p));
  const auto expected = cs2csFromGeodetic(geodetic, "EPSG:28992");
  ASSERT_EQ(expected.size(), kEnuPoints.size());
  for (size_t i = 0; i < kEnuPoints.size(); ++i) {
    const Eigen::Vector3d ours = transform.fromEnu(kEnuPoints[i]);
    EXPECT_LT((ours - expected[i]).head<2>().cwiseAbs().maxCoeff(), 1e-3) << "point " << i << ": " << ours.transpose();
    EXPECT_NEAR(ours.z(), geodetic[i].height, 1e-9);
  }
}

TEST(CrsTransform, CompoundCrsWithoutItsGeoidKeepsTheHorizontalDatumShift) {
  // EPSG:7415 = RD New + NAP height. Without the NAP geoid grid PROJ's own best guess for the
  // compound CRS is a "ballpark" operation that also drops the Amersfoort datum shift (about 100 m
  // off); we convert the horizontal part as RD New (as cs2cs EPSG:4979 EPSG:28992 does) and let
  // heights pass through.
  const Georeference georeference = delft();
  const CrsTransform compound(georeference, georeference.resolveCrs("EPSG:7415"));
  const CrsTransform horizontal(georeference, georeference.resolveCrs("EPSG:28992"));
  std::vector<GeodeticPoint> geodetic;
  for (const auto& p : kEnuPoints) geodetic.push_back(compound.enuToGeodetic(p));
  const auto expected = cs2csFromGeodetic(geodetic, "EPSG:28992");
  for (size_t i = 0; i < kEnuPoints.size(); ++i) {
    const Eigen::Vector3d ours = compound.fromEnu(kEnuPoints[i]);
    EXPECT_LT((ours - expected[i]).head<2>().cwiseAbs().maxCoeff(), 1e-3) << "point " << i;
    EXPECT_NEAR(ours.z(), geodetic[i].height, 1e-9) << "point " << i;
    EXPECT_EQ(ours, horizontal.fromEnu(kEnuPoints[i]));
    // EPSG's reverse of a Helmert transformation (its parameters negated) is exact to a millimetre.
    EXPECT_LT((compound.toEnu(ours) - kEnuPoints[i]).norm(), 1e-3) << "point " << i;
  }
  const auto ballpark = cs2csFromGeodetic({geodetic.front()}, "EPSG:7415");
  EXPECT_GT((ballpark.front() - compound.fromEnu(kEnuPoints.front())).head<2>().norm(), 50.0)
      << "PROJ now converts EPSG:7415 properly: the pass-through of heights can go";
}

// Projected CRSs whose axes are easting, northing (cs2cs prints a CRS's own axis order; ours is
// always x = easting).
TEST(CrsTransform, OtherProjectionsMatchCs2csAndRoundTrip) {
  const std::vector<std::pair<Georeference, std::string>> cases = {
      {shenzhen(), "EPSG:3857"}, {sydney(), "EPSG:3577"}, {delft(), "EPSG:25831"}};
  for (const auto& [georeference, request] : cases) {
    const CrsTransform transform(georeference, georeference.resolveCrs(request));
    ASSERT_EQ(transform.target().kind, Crs::Kind::Projected) << request;
    std::vector<GeodeticPoint> geodetic;
    for (const auto& p : kEnuPoints) geodetic.push_back(transform.enuToGeodetic(p));
    const auto expected = cs2csFromGeodetic(geodetic, request);
    ASSERT_EQ(expected.size(), kEnuPoints.size()) << request;
    for (size_t i = 0; i < kEnuPoints.size(); ++i) {
      const Eigen::Vector3d ours = transform.fromEnu(kEnuPoints[i]);
      EXPECT_LT((ours - expected[i]).head<2>().cwiseAbs().maxCoeff(), 1e-3) << request << " point " << i;
      EXPECT_LT((transform.toEnu(ours) - kEnuPoints[i]).norm(), 1e-6) << request << " point " << i;
      EXPECT_NEAR(ours.z(), geodetic[i].height, 1e-9) << request << " point " << i;
    }
  }
}

TEST(CrsTransform, NationalGridConvergenceAndScaleFactorMatchProj) {
  const Georeference georeference = delft();
  const CrsTransform transform(georeference, georeference.resolveCrs("EPSG:28992"));
  // PROJ's own factors of the RD New projection (on the Bessel ellipsoid, where PROJ's -V works).
  const std::string projection = runTool("projinfo", "proj-bin", "-q -o PROJ EPSG:28992");
  std::string input;
  std::vector<Eigen::Vector3d> bessel;
  for (const auto& p : kEnuPoints) {
    const GeodeticPoint g = transform.enuToGeodetic(p);
    bessel.push_back(firstThreeOfEachLine(runTool("cs2cs", "proj-bin", "-f %.12f EPSG:4979 EPSG:4289",
                                                  formatted(g.lat) + " " + formatted(g.lon) + " 0\n"))
                         .front());
    input += formatted(bessel.back().y()) + " " + formatted(bessel.back().x()) + "\n";
  }
  std::istringstream lines(runTool("proj", "proj-bin", "-V " + projection.substr(0, projection.find(" +type=crs")), input));
  std::vector<double> scales, convergences;
  for (std::string line; std::getline(lines, line);) {
    const std::vector<double> numbers = numbersIn(line.substr(line.find(':') + 1));
    if (line.rfind("Parallel scale (k)", 0) == 0 && !numbers.empty()) scales.push_back(numbers.front());
    if (line.rfind("Convergence", 0) == 0 && !numbers.empty()) convergences.push_back(numbers.back());
  }
  ASSERT_EQ(scales.size(), kEnuPoints.size());
  ASSERT_EQ(convergences.size(), kEnuPoints.size());
  // Ours are against WGS 84 (true north, geodesic lengths on its ellipsoid); PROJ's -V against
  // Bessel's. The datum shift between the two (Amersfoort to WGS 84: a scale of about 4 ppm and
  // rotations of about 1") separates them by that much.
  for (size_t i = 0; i < kEnuPoints.size(); ++i) {
    EXPECT_NEAR(transform.scaleFactor(kEnuPoints[i]), scales[i], 5e-6) << "point " << i;
    EXPECT_NEAR(transform.gridConvergenceDeg(kEnuPoints[i]), convergences[i], 5e-4) << "point " << i;
  }
}

}  // namespace
}  // namespace aerial_lift
