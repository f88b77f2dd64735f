#include "aerial_lift/geo/crs.h"

#include <gtest/gtest.h>

#include "aerial_lift/core/error.h"
#include "external_tools.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

using testing::compactWkt;
using testing::runTool;
using testing::shellQuote;

std::string gdalWkt1(const std::string& definition) {
  return compactWkt(runTool("gdalsrsinfo", "gdal-bin", "-o wkt1 " + shellQuote(definition)));
}

TEST(Crs, NorthernUtmZoneMatchesGdalsrsinfo) {
  const Crs crs = utmCrs(50, true);
  EXPECT_EQ(crs.kind, Crs::Kind::Utm);
  EXPECT_TRUE(crs.projected());
  EXPECT_EQ(crs.epsg, 32650);
  EXPECT_EQ(crs.zone, 50);
  EXPECT_TRUE(crs.north);
  EXPECT_EQ(crs.name, "WGS 84 / UTM zone 50N");
  EXPECT_EQ(crs.code(), "EPSG:32650");
  EXPECT_EQ(crs.ogcUrl(), "https://www.opengis.net/def/crs/EPSG/0/32650");
  EXPECT_EQ(crs.wkt1.find('\n'), std::string::npos);
  EXPECT_EQ(compactWkt(crs.wkt1), gdalWkt1("EPSG:32650"));
  EXPECT_NE(crs.wkt1.find("PARAMETER[\"central_meridian\",117]"), std::string::npos);
}

TEST(Crs, SouthernUtmZoneMatchesGdalsrsinfo) {
  const Crs crs = utmCrs(56, false);
  EXPECT_EQ(crs.epsg, 32756);
  EXPECT_FALSE(crs.north);
  EXPECT_EQ(crs.name, "WGS 84 / UTM zone 56S");
  EXPECT_EQ(crs.code(), "EPSG:32756");
  EXPECT_EQ(crs.ogcUrl(), "https://www.opengis.net/def/crs/EPSG/0/32756");
  EXPECT_EQ(compactWkt(crs.wkt1), gdalWkt1("EPSG:32756"));
  EXPECT_NE(crs.wkt1.find("PARAMETER[\"false_northing\",10000000]"), std::string::npos);
}

TEST(Crs, RejectsZonesOutOfRange) {
  EXPECT_THROW(utmCrs(0, true), Error);
  EXPECT_THROW(utmCrs(61, false), Error);
}

TEST(Crs, LocalEnuIsALocalCsInMetresThatGdalReadsBackUnchanged) {
  const Crs crs = localEnuCrs({22.5431, 113.9366, 12.5});
  EXPECT_EQ(crs.kind, Crs::Kind::LocalEnu);
  EXPECT_FALSE(crs.projected());
  EXPECT_EQ(crs.epsg, 0);
  EXPECT_EQ(crs.name, "Local ENU at 22.5431N 113.9366E");
  EXPECT_EQ(crs.code(), "ENU");
  EXPECT_EQ(crs.ogcUrl(), "");
  EXPECT_EQ(crs.wkt1.rfind("LOCAL_CS[\"Local ENU at 22.5431N 113.9366E\"", 0), 0u);
  EXPECT_NE(crs.wkt1.find("12.5 m above the WGS 84 ellipsoid"), std::string::npos);
  EXPECT_NE(crs.wkt1.find("UNIT[\"metre\",1"), std::string::npos);
  EXPECT_EQ(gdalWkt1(crs.wkt1), crs.wkt1);
  EXPECT_EQ(localEnuCrs({-33.8688, -70.5, 0}).name, "Local ENU at 33.8688S 70.5W");
}

TEST(Crs, StandardUtmZones) {
  EXPECT_EQ(standardUtmZone(22.5431, 113.9366), 49);  // zone 50 starts at 114°E
  EXPECT_EQ(standardUtmZone(22.5431, 114.0), 50);
  EXPECT_EQ(standardUtmZone(-33.8688, 151.2093), 56);
  EXPECT_EQ(standardUtmZone(0.0, -180.0), 1);
  EXPECT_EQ(standardUtmZone(0.0, 179.9), 60);
  // Norway: 56°N–64°N, 3°E–12°E is zone 32 (the 6° rule says 31).
  EXPECT_EQ(standardUtmZone(60.0, 5.0), 32);
  // Svalbard: zones 31, 33, 35 and 37 only (the 6° rule says 32 and 34).
  EXPECT_EQ(standardUtmZone(78.0, 10.0), 33);
  EXPECT_EQ(standardUtmZone(78.0, 22.0), 35);
  EXPECT_EQ(standardUtmZone(85.0, 0.0), 0);   // UPS north
  EXPECT_EQ(standardUtmZone(-81.0, 0.0), 0);  // UPS south
  EXPECT_THROW(standardUtmZone(91.0, 0.0), Error);
}

}  // namespace
}  // namespace aerial_lift

namespace aerial_lift {
namespace {

TEST(Crs, CompoundNationalGridFromItsEpsgCode) {
  const Crs crs = crsFromDefinition("EPSG:7415");
  EXPECT_EQ(crs.kind, Crs::Kind::Projected);
  EXPECT_TRUE(crs.projected());
  EXPECT_EQ(crs.epsg, 7415);
  EXPECT_EQ(crs.horizontal_epsg, 28992);
  EXPECT_EQ(crs.vertical_epsg, 5709);
  EXPECT_EQ(crs.name, "Amersfoort / RD New + NAP height");
  EXPECT_EQ(crs.code(), "EPSG:7415");
  EXPECT_EQ(crs.ogcUrl(), "https://www.opengis.net/def/crs/EPSG/0/7415");
  EXPECT_EQ(crs.wkt1.rfind("COMPD_CS[\"Amersfoort / RD New + NAP height\"", 0), 0u) << crs.wkt1;
  EXPECT_EQ(compactWkt(crs.wkt1), compactWkt(runTool("gdalsrsinfo", "gdal-bin", "-o wkt1 EPSG:7415")));
}

TEST(Crs, ProjectedPlusVerticalCodesAndIdentifiedWkt) {
  const Crs pair = crsFromDefinition("epsg:28992+5709");
  EXPECT_EQ(pair.horizontal_epsg, 28992);
  EXPECT_EQ(pair.vertical_epsg, 5709);
  EXPECT_EQ(crsFromDefinition(pair.code()).code(), pair.code());
  // A WKT without authority codes (ESRI's dialect) is identified as the EPSG CRS it equals.
  const std::string esri = runTool("gdalsrsinfo", "gdal-bin", "-o wkt_esri EPSG:28992");
  ASSERT_EQ(esri.find("AUTHORITY"), std::string::npos);
  const Crs identified = crsFromDefinition(esri);
  EXPECT_EQ(identified.epsg, 28992);
  EXPECT_EQ(identified.vertical_epsg, 0);
  EXPECT_EQ(identified.code(), "EPSG:28992");
  // A UTM code comes back as the UTM kind (GeographicLib's exact UTM).
  const Crs utm = crsFromDefinition("EPSG:32617");
  EXPECT_EQ(utm.kind, Crs::Kind::Utm);
  EXPECT_EQ(utm.zone, 17);
}

TEST(Crs, RejectsWhatIsNotAMetricProjectedCrs) {
  for (const auto& [definition, problem] : std::vector<std::pair<std::string, std::string>>{
           {"EPSG:4326", "is not a projected CRS"},
           {"EPSG:4978", "is not a projected CRS"},
           {"EPSG:5709", "is not a projected CRS"},
           {"EPSG:2225", "is not in metres"},
           {"EPSG:424242", "unknown CRS"},
           {"", "empty CRS definition"},
           {"PROJCS[\"nonsense\"", "unknown CRS"}}) {
    try {
      crsFromDefinition(definition);
      ADD_FAILURE() << definition << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << definition << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aerial_lift
