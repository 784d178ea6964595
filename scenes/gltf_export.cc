#include "scenes/gltf_export.h"

#include <tiny_gltf.h>

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/version.h"

namespace grove::scenes {
namespace {

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kLinear = 9729;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071;
constexpr int kRepeat = 10497;

const char* ClassName(core::IdClass c) {
  switch (c) {
    case core::IdClass::kGround:
      return "ground";
    case core::IdClass::kTrunk:
      return "trunk";
    case core::IdClass::kLeaf:
      return "leaf";
    case core::IdClass::kFruit:
      return "fruit";
    case core::IdClass::kOccluder:
      return "occluder";
    default:
      return "nothing";
  }
}

class GlbBuilder {
 public:
  explicit GlbBuilder(size_t expected_bytes) {
    model_.buffers.emplace_back();
    model_.buffers[0].data.reserve(expected_bytes);
  }

  // Appends bytes as a new buffer view (4-byte aligned); returns its index.
  int AddView(const void* bytes, size_t size, int target) {
    auto& data = model_.buffers[0].data;
    while (data.size() % 4 != 0) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  template <class T>
  int AddAccessor(const std::vector<T>& values, int components, int type, int target, int component_type, bool with_bounds) {
    tinygltf::Accessor a;
    a.bufferView = AddView(values.data(), values.size() * sizeof(T), target);
    a.componentType = component_type;
    a.count = values.size() * sizeof(T) / (components * 4);
    a.type = type;
    if (with_bounds) {
      const auto* f = reinterpret_cast<const float*>(values.data());
      a.minValues.assign(components, std::numeric_limits<double>::infinity());
      a.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for (size_t i = 0; i < a.count; ++i) {
        for (int c = 0; c < components; ++c) {
          a.minValues[c] = std::min(a.minValues[c], static_cast<double>(f[i * components + c]));
          a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(f[i * components + c]));
        }
      }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  int AddTexture(const core::Image& image, int wrap, const std::string& name) {
    const std::vector<std::uint8_t> png = core::EncodePng(image);
    tinygltf::Image img;
    img.name = name;
    img.mimeType = "image/png";
    img.bufferView = AddView(png.data(), png.size(), 0);
    model_.images.push_back(img);
    tinygltf::Sampler sampler;
    sampler.magFilter = kLinear;
    sampler.minFilter = kLinearMipmapLinear;
    sampler.wrapS = wrap;
    sampler.wrapT = wrap;
    model_.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.name = name;
    texture.source = static_cast<int>(model_.images.size() - 1);
    texture.sampler = static_cast<int>(model_.samplers.size() - 1);
    model_.textures.push_back(texture);
    return static_cast<int>(model_.textures.size() - 1);
  }

  int AddMesh(const Part& part, int material) {
    const Mesh& m = part.mesh;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = material;
    prim.attributes["POSITION"] =
        AddAccessor(m.positions, 3, TINYGLTF_TYPE_VEC3, kArrayBuffer, TINYGLTF_COMPONENT_TYPE_FLOAT, true);
    prim.attributes["NORMAL"] = AddAccessor(m.normals, 3, TINYGLTF_TYPE_VEC3, kArrayBuffer, TINYGLTF_COMPONENT_TYPE_FLOAT, false);
    if (!m.uvs.empty()) {
      prim.attributes["TEXCOORD_0"] =
          AddAccessor(m.uvs, 2, TINYGLTF_TYPE_VEC2, kArrayBuffer, TINYGLTF_COMPONENT_TYPE_FLOAT, false);
    }
    std::vector<float> instance(m.ids.size());
    for (size_t i = 0; i < m.ids.size(); ++i) instance[i] = static_cast<float>(core::InstanceOfId(m.ids[i]));
    prim.attributes["_INSTANCE"] =
        AddAccessor(instance, 1, TINYGLTF_TYPE_SCALAR, kArrayBuffer, TINYGLTF_COMPONENT_TYPE_FLOAT, false);
    prim.indices =
        AddAccessor(m.triangles, 1, TINYGLTF_TYPE_SCALAR, kElementArrayBuffer, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, false);
    tinygltf::Mesh mesh;
    mesh.name = part.name;
    mesh.primitives.push_back(prim);
    model_.meshes.push_back(mesh);
    return static_cast<int>(model_.meshes.size() - 1);
  }

  int AddNode(tinygltf::Node node) {
    model_.nodes.push_back(std::move(node));
    return static_cast<int>(model_.nodes.size() - 1);
  }

  tinygltf::Model& model() { return model_; }

 private:
  tinygltf::Model model_;
};

tinygltf::Material MakeMaterial(Material kind, int leaf_texture, int ground_texture) {
  tinygltf::Material m;
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 0.9;
  auto color = [&](double r, double g, double b) { m.pbrMetallicRoughness.baseColorFactor = {r, g, b, 1.0}; };
  switch (kind) {
    case Material::kGround:
      m.name = "ground";
      m.pbrMetallicRoughness.baseColorTexture.index = ground_texture;
      break;
    case Material::kTrunk:
      m.name = "trunk";
      color(0.33, 0.24, 0.16);
      break;
    case Material::kLeaf:
      m.name = "leaf";
      m.pbrMetallicRoughness.baseColorTexture.index = leaf_texture;
      m.alphaMode = "MASK";
      m.alphaCutoff = 0.5;
      m.doubleSided = true;
      m.pbrMetallicRoughness.roughnessFactor = 0.6;
      break;
    case Material::kRipeFruit:
      m.name = "fruit_ripe";
      color(0.95, 0.45, 0.04);
      m.pbrMetallicRoughness.roughnessFactor = 0.5;
      break;
    case Material::kUnripeFruit:
      m.name = "fruit_unripe";
      color(0.30, 0.50, 0.08);
      m.pbrMetallicRoughness.roughnessFactor = 0.5;
      break;
    case Material::kEnvelope:
      m.name = "envelope";
      color(0.18, 0.38, 0.11);
      break;
  }
  return m;
}

tinygltf::Value PartExtras(const Part& part, const Grove& grove) {
  tinygltf::Value::Object extras;
  extras["class"] = tinygltf::Value(std::string(ClassName(part.id_class)));
  extras["class_id"] = tinygltf::Value(static_cast<int>(part.id_class));
  extras["tree"] = tinygltf::Value(part.tree);
  const int number = part.occluder != 0 ? part.occluder : part.tree;
  extras["id_base"] = tinygltf::Value(static_cast<int>(core::MakeId(part.id_class, static_cast<std::uint32_t>(number), 0)));
  extras["instance_attribute"] = tinygltf::Value(std::string("_INSTANCE"));
  if (part.occluder != 0) {  // the mesh is the rest pose; truth/occluder_poses.csv moves it per frame
    const OccluderTruth& o = grove.occluders[part.occluder - 1];
    extras["occluder"] = tinygltf::Value(part.occluder);
    extras["pivot"] = tinygltf::Value(
        tinygltf::Value::Array{tinygltf::Value(o.pivot.x()), tinygltf::Value(o.pivot.y()), tinygltf::Value(o.pivot.z())});
  }
  return tinygltf::Value(extras);
}

}  // namespace

std::string ExportGlb(const Grove& grove) {
  size_t expected_bytes = 1 << 20;  // textures and alignment
  for (const Part& p : grove.parts) {
    // position, normal, uv, instance per vertex; 3 indices per triangle
    expected_bytes += p.mesh.VertexCount() * (12 + 12 + 8 + 4) + p.mesh.TriangleCount() * 12;
  }
  GlbBuilder b(expected_bytes);
  tinygltf::Model& model = b.model();
  model.asset.version = "2.0";
  model.asset.generator = std::string("Virtual Grove ") + core::kVersion;
  const int leaf_texture = b.AddTexture(grove.leaf_atlas, kClampToEdge, "leaf_atlas");
  const int ground_texture = b.AddTexture(grove.ground_texture, kRepeat, "soil");

  std::map<Material, int> materials;
  auto material_index = [&](Material kind) {
    auto [it, inserted] = materials.try_emplace(kind, static_cast<int>(model.materials.size()));
    if (inserted) model.materials.push_back(MakeMaterial(kind, leaf_texture, ground_texture));
    return it->second;
  };

  // glTF is Y-up; the world (and every truth CSV) is Z-up. One root node turns the world −90°
  // about x, (x, y, z) → (x, z, −y), so that viewers stand the grove upright; the meshes below it
  // keep the world's coordinates.
  tinygltf::Node root;
  root.name = "world_z_up";
  root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
  tinygltf::Value::Object root_extras;
  root_extras["frame"] = tinygltf::Value(std::string("world: x east, y north, z up, metres; this node makes it Y-up"));
  root.extras = tinygltf::Value(root_extras);
  const int root_index = b.AddNode(std::move(root));
  std::vector<int> top_level;  // the root's children

  tinygltf::Scene scene;
  scene.name = "grove";
  scene.nodes.push_back(root_index);
  std::map<int, int> tree_nodes;  // tree number -> node index
  std::map<int, const TreeTruth*> truths;
  for (const TreeTruth& t : grove.trees) truths[t.tree] = &t;
  for (const Part& part : grove.parts) {
    tinygltf::Node node;
    node.name = part.name;
    node.mesh = b.AddMesh(part, material_index(part.material));
    node.extras = PartExtras(part, grove);
    const int index = b.AddNode(std::move(node));
    if (part.tree == 0) {
      top_level.push_back(index);
      continue;
    }
    auto it = tree_nodes.find(part.tree);
    if (it == tree_nodes.end()) {
      tinygltf::Node tree;
      char name[32];
      std::snprintf(name, sizeof(name), "tree_%04d", part.tree);
      tree.name = name;
      tinygltf::Value::Object extras;
      extras["tree"] = tinygltf::Value(part.tree);
      if (const TreeTruth* t = truths[part.tree]) {
        extras["row"] = tinygltf::Value(t->row);
        extras["index"] = tinygltf::Value(t->index);
        extras["canopy_id"] = tinygltf::Value(static_cast<int>(t->canopy_id));
      }
      tree.extras = tinygltf::Value(extras);
      it = tree_nodes.emplace(part.tree, b.AddNode(std::move(tree))).first;
      top_level.push_back(it->second);
    }
    model.nodes[it->second].children.push_back(index);
  }
  model.nodes[root_index].children = top_level;
  tinygltf::Value::Object scene_extras;
  scene_extras["id_scheme"] = tinygltf::Value(std::string("id = class * 2^28 + tree * 2^16 + instance"));
  scene_extras["seed"] = tinygltf::Value(std::to_string(grove.seed));
  scene.extras = tinygltf::Value(scene_extras);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, true)) {
    throw core::RuntimeError("glTF export failed");
  }
  return std::move(stream).str();
}

}  // namespace grove::scenes
