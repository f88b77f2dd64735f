#include "aerial_lift/exporters/gltf_writer.h"

#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/error.h"
#include "aerial_lift/exporters/projected_building.h"

namespace aerial_lift {
namespace {

constexpr int kArrayBuffer = 34962;  // bufferView target of vertex attributes
constexpr std::int64_t kIntegerNoData = -1;
constexpr double kRealNoData = -9999.0;

// tinygltf's values (extensions, extras) from JSON.
tinygltf::Value toValue(const nlohmann::json& json) {
  if (json.is_object()) {
    tinygltf::Value::Object object;
    for (const auto& [key, value] : json.items()) object[key] = toValue(value);
    return tinygltf::Value(std::move(object));
  }
  if (json.is_array()) {
    tinygltf::Value::Array array;
    for (const auto& value : json) array.push_back(toValue(value));
    return tinygltf::Value(std::move(array));
  }
  if (json.is_boolean()) return tinygltf::Value(json.get<bool>());
  if (json.is_number_integer() && json.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
      json.get<std::int64_t>() <= std::numeric_limits<int>::max())
    return tinygltf::Value(json.get<int>());
  if (json.is_number()) return tinygltf::Value(json.get<double>());
  if (json.is_string()) return tinygltf::Value(json.get<std::string>());
  return tinygltf::Value();
}

// The one buffer of the file, every view starting on an 8-byte boundary (EXT_structural_metadata
// asks that of property values).
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  int addView(const void* data, std::size_t bytes, int target = 0) {
    std::vector<unsigned char>& buffer = model_.buffers[0].data;
    buffer.resize((buffer.size() + 7) / 8 * 8, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    if (target != 0) view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + bytes);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  template <typename T>
  int addView(const std::vector<T>& values, int target = 0) {
    return addView(values.data(), values.size() * sizeof(T), target);
  }

 private:
  tinygltf::Model& model_;
};

int addFloatAccessor(tinygltf::Model& model, BufferBuilder& buffer, const std::vector<float>& values, int components,
                     bool with_bounds) {
  tinygltf::Accessor accessor;
  accessor.bufferView = buffer.addView(values, kArrayBuffer);
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.count = values.size() / static_cast<std::size_t>(components);
  accessor.type = components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_SCALAR;
  if (with_bounds) {
    accessor.minValues.assign(static_cast<std::size_t>(components), std::numeric_limits<double>::infinity());
    accessor.maxValues.assign(static_cast<std::size_t>(components), -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t c = i % static_cast<std::size_t>(components);
      accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
      accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
    }
  }
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

void addMaterials(tinygltf::Model& model) {
  // Ground, wall, roof: in the order of SurfaceType.
  const std::array<std::pair<const char*, std::array<double, 4>>, 3> materials = {{
      {"ground", {0.45, 0.45, 0.42, 1.0}},
      {"wall", {0.85, 0.83, 0.78, 1.0}},
      {"roof", {0.72, 0.30, 0.22, 1.0}},
  }};
  for (const auto& [name, color] : materials) {
    tinygltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.baseColorFactor.assign(color.begin(), color.end());
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    model.materials.push_back(material);
  }
}

// One primitive of `surface`'s triangles (flat normals) added to `mesh`; none when it has no such triangle.
void addSurfacePrimitive(tinygltf::Model& model, BufferBuilder& buffer, tinygltf::Mesh& mesh,
                         const BuildingMesh& source, SurfaceType surface, const GltfPlacement& placement,
                         std::size_t feature_row) {
  std::vector<float> positions, normals;
  const auto yUp = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), v.z(), -v.y()); };
  for (std::size_t t = 0; t < source.triangles.size(); ++t) {
    if (source.surfaces[t] != surface) continue;
    std::array<Eigen::Vector3d, 3> corners;
    for (int k = 0; k < 3; ++k) corners[k] = source.vertices[source.triangles[t][k]] - placement.origin;
    Eigen::Vector3d normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
    normal = normal.norm() > 0.0 ? Eigen::Vector3d(normal.normalized()) : Eigen::Vector3d::UnitZ();
    for (const Eigen::Vector3d& corner : corners) {
      const Eigen::Vector3d p = yUp(corner), n = yUp(normal);
      positions.insert(positions.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
      normals.insert(normals.end(), {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())});
    }
  }
  if (positions.empty()) return;
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = static_cast<int>(surface);
  primitive.attributes["POSITION"] = addFloatAccessor(model, buffer, positions, 3, true);
  primitive.attributes["NORMAL"] = addFloatAccessor(model, buffer, normals, 3, false);
  const std::vector<float> feature(positions.size() / 3, static_cast<float>(feature_row));
  primitive.attributes["_FEATURE_ID_0"] = addFloatAccessor(model, buffer, feature, 1, false);
  primitive.extensions["EXT_mesh_features"] = toValue(
      {{"featureIds", nlohmann::json::array({{{"featureCount", 1}, {"attribute", 0}, {"propertyTable", 0}}})}});
  mesh.primitives.push_back(primitive);
}

nlohmann::json metadataSchema() {
  nlohmann::json properties = nlohmann::json::object();
  for (const BuildingAttribute& attribute : buildingAttributes()) {
    nlohmann::json property = {{"description", attribute.description}};
    if (attribute.type == AttributeType::Integer) {
      property.update({{"type", "SCALAR"}, {"componentType", "INT64"}, {"noData", kIntegerNoData}});
    } else if (attribute.type == AttributeType::Real) {
      property.update({{"type", "SCALAR"}, {"componentType", "FLOAT64"}, {"noData", kRealNoData}});
    } else {
      property.update({{"type", "STRING"}, {"noData", ""}});
    }
    properties[attribute.name] = property;
  }
  return {{"id", "aerial_lift"},
          {"classes", {{"building", {{"name", "Building"}, {"properties", properties}}}}}};
}

// The property table of the buildings, one row each, in their order.
nlohmann::json propertyTable(BufferBuilder& buffer, const std::vector<GltfBuilding>& buildings) {
  nlohmann::json properties = nlohmann::json::object();
  const std::vector<BuildingAttribute>& attributes = buildingAttributes();
  for (std::size_t a = 0; a < attributes.size(); ++a) {
    if (attributes[a].type == AttributeType::Text) {
      std::string text;
      std::vector<std::uint32_t> offsets = {0};
      for (const GltfBuilding& building : buildings) {
        if (const auto* value = std::get_if<std::string>(&building.attributes[a])) text += *value;
        offsets.push_back(static_cast<std::uint32_t>(text.size()));
      }
      if (text.empty()) continue;  // every value is noData: the property is left out (a view may not be empty)
      properties[attributes[a].name] = {{"values", buffer.addView(text.data(), text.size())},
                                        {"stringOffsets", buffer.addView(offsets)},
                                        {"stringOffsetType", "UINT32"}};
    } else if (attributes[a].type == AttributeType::Integer) {
      std::vector<std::int64_t> values;
      for (const GltfBuilding& building : buildings) {
        const auto* value = std::get_if<std::int64_t>(&building.attributes[a]);
        values.push_back(value ? *value : kIntegerNoData);
      }
      properties[attributes[a].name] = {{"values", buffer.addView(values)}};
    } else {
      std::vector<double> values;
      for (const GltfBuilding& building : buildings) {
        const auto* value = std::get_if<double>(&building.attributes[a]);
        values.push_back(value ? *value : kRealNoData);
      }
      properties[attributes[a].name] = {{"values", buffer.addView(values)}};
    }
  }
  return {{"class", "building"}, {"count", buildings.size()}, {"properties", properties}};
}

void checkMesh(const GltfBuilding& building) {
  if (!building.mesh || building.mesh->triangles.empty())
    throw Error("building " + std::to_string(building.id) + ": no mesh to write as glTF");
  if (building.mesh->surfaces.size() != building.mesh->triangles.size())
    throw Error("building " + std::to_string(building.id) + ": one surface type per triangle expected");
  for (const auto& triangle : building.mesh->triangles)
    for (const std::uint32_t index : triangle)
      if (index >= building.mesh->vertices.size())
        throw Error("building " + std::to_string(building.id) + ": triangle index " + std::to_string(index) +
                    " out of range");
}

}  // namespace

std::string buildingsGlb(const std::vector<GltfBuilding>& buildings, const GltfPlacement& placement,
                         const nlohmann::json& scene_extras) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "aerial_lift " AERIAL_LIFT_VERSION;
  addMaterials(model);
  BufferBuilder buffer(model);

  tinygltf::Node root;
  root.name = "buildings";
  if (placement.translate_root)
    root.translation = {placement.origin.x(), placement.origin.z(), -placement.origin.y()};
  for (std::size_t row = 0; row < buildings.size(); ++row) {
    const GltfBuilding& building = buildings[row];
    checkMesh(building);
    tinygltf::Mesh mesh;
    mesh.name = "building_" + std::to_string(building.id);
    for (const SurfaceType surface : {SurfaceType::Ground, SurfaceType::Wall, SurfaceType::Roof})
      addSurfacePrimitive(model, buffer, mesh, *building.mesh, surface, placement, row);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = mesh.name;
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    node.extras = toValue(attributesJson(building.attributes));
    model.nodes.push_back(node);
    root.children.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  model.nodes.push_back(root);
  tinygltf::Scene scene;
  scene.name = "buildings";
  scene.nodes = {static_cast<int>(model.nodes.size() - 1)};
  scene.extras = toValue(scene_extras);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  const nlohmann::json table = propertyTable(buffer, buildings);
  model.extensions["EXT_structural_metadata"] =
      toValue({{"schema", metadataSchema()}, {"propertyTables", nlohmann::json::array({table})}});
  model.extensionsUsed = {"EXT_mesh_features", "EXT_structural_metadata"};
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);

  std::ostringstream bytes;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, bytes, false, true)) throw Error("glTF: tinygltf could not serialise the model");
  return bytes.str();
}

void writeGltf(const std::filesystem::path& path, const BuildingExportContext& context,
               std::optional<std::uint32_t> building_id) {
  const std::vector<ProjectedBuilding> projected = projectBuildings(context, path.string());
  std::vector<GltfBuilding> buildings;
  Eigen::AlignedBox3d bounds;
  for (const ProjectedBuilding& building : projected) {
    if (building_id && building.source->id != *building_id) continue;
    const BuildingMesh& mesh = building.lod22 ? *building.lod22 : building.lod12;
    buildings.push_back({building.source->id, &mesh, building.attributes});
    for (const Eigen::Vector3d& v : mesh.vertices) bounds.extend(v);
  }
  if (buildings.empty())
    throw fileError(path, building_id ? "no building " + std::to_string(*building_id) + " in the inventory"
                                      : std::string("the inventory has no building to write"));
  GltfPlacement placement;
  placement.origin = bounds.min().array().floor();
  const std::string software = context.software.empty() ? "aerial_lift " AERIAL_LIFT_VERSION : context.software;
  const nlohmann::json extras = {{"origin", {placement.origin.x(), placement.origin.y(), placement.origin.z()}},
                                 {"y_up", "glTF (x, y, z) = (x - origin_x, z - origin_z, -(y - origin_y)) of the CRS"},
                                 {"crs", context.crs.code()},
                                 {"crs_name", context.crs.name},
                                 {"crs_wkt", context.crs.wkt1},
                                 {"software", software}};
  writeTextFileAtomically(path, buildingsGlb(buildings, placement, extras));
}

}  // namespace aerial_lift
