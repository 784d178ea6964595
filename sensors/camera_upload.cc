// GlScene's upload (camera_scene.h): each part's triangles grouped by a grid cell into chunks
// with their boxes, for culling; the ground also as a fine grid for the pushbroom panorama.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/QR>

#include "sensors/camera_scene.h"

namespace grove::sensors {
namespace {

struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  std::uint32_t id;
};

constexpr float kPushbroomGroundCell_m = 0.1f;

// A flat mesh's bounding rectangle (x, y) as a grid of `cell`-sized squares at its height, with
// its (affine) texture coordinates, normal and id.
scenes::Mesh Tessellate(const scenes::Mesh& flat, float cell) {
  Eigen::Vector3f lo = flat.positions[0], hi = lo;
  for (const auto& p : flat.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // uv = A · (x, y, 1), exact for the rectangle's affine texture map.
  Eigen::MatrixXd xy(flat.VertexCount(), 3), uv(flat.VertexCount(), 2);
  for (size_t i = 0; i < flat.VertexCount(); ++i) {
    xy.row(i) << flat.positions[i].x(), flat.positions[i].y(), 1.0;
    if (!flat.uvs.empty()) uv.row(i) << flat.uvs[i].x(), flat.uvs[i].y();
  }
  const Eigen::MatrixXd a = flat.uvs.empty() ? Eigen::MatrixXd::Zero(3, 2) : Eigen::MatrixXd(xy.colPivHouseholderQr().solve(uv));
  const int nx = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)));
  scenes::Mesh grid;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const float x = lo.x() + (hi.x() - lo.x()) * i / nx, y = lo.y() + (hi.y() - lo.y()) * j / ny;
      grid.positions.emplace_back(x, y, lo.z());
      grid.normals.push_back(flat.normals[0]);
      const Eigen::Vector2d t = (Eigen::RowVector3d(x, y, 1.0) * a).transpose();
      if (!flat.uvs.empty()) grid.uvs.push_back(t.cast<float>());
      grid.ids.push_back(flat.ids[0]);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t v = static_cast<std::uint32_t>(j * (nx + 1) + i), up = v + nx + 1;
      grid.triangles.push_back({v, v + 1, up + 1});
      grid.triangles.push_back({v, up + 1, up});
    }
  }
  return grid;
}

constexpr float kChunkSize_m = 1.0f;  // grid cell that groups a part's triangles for culling

}  // namespace

void GlScene::Upload(const scenes::Grove& grove) {
  for (const scenes::Part& part : grove.parts) {
    if (part.mesh.TriangleCount() == 0) continue;
    if (part.material != scenes::Material::kGround) {
      UploadPart(grove, part, part.mesh, DrawPart::kEveryView);
      continue;
    }
    // The ground's few large triangles for the frames; a fine grid of it for the pushbroom,
    // whose map from the view is not projective and bends only small triangles little.
    UploadPart(grove, part, part.mesh, DrawPart::kNotPushbroom);
    UploadPart(grove, part, Tessellate(part.mesh, kPushbroomGroundCell_m), DrawPart::kPushbroomOnly);
  }
  // Grouped by pose owner, then material: Draw rebinds programs, textures and model uniforms
  // only where these change.
  std::stable_sort(parts.begin(), parts.end(), [](const DrawPart& a, const DrawPart& b) {
    return std::pair(a.occluder, a.material) < std::pair(b.occluder, b.material);
  });
  g.glBindVertexArray(0);
}

void GlScene::UploadPart(const scenes::Grove& grove, const scenes::Part& part, const scenes::Mesh& m, DrawPart::Views views) {
  {
    std::vector<Vertex> vertices(m.VertexCount());
    for (size_t i = 0; i < m.VertexCount(); ++i) {
      Vertex& v = vertices[i];
      for (int k = 0; k < 3; ++k) {
        v.position[k] = m.positions[i][k];
        v.normal[k] = m.normals[i][k];
      }
      v.uv[0] = m.uvs.empty() ? 0.0f : m.uvs[i].x();
      v.uv[1] = m.uvs.empty() ? 0.0f : m.uvs[i].y();
      v.id = m.ids[i];
    }
    // Triangles grouped by the grid cell of their centroid, each cell one chunk; an occluder is
    // one chunk, whose box holds it in any pose (a ball about its pivot).
    struct Keyed {
      std::array<int, 3> cell;
      size_t triangle;
    };
    std::vector<Keyed> keyed(m.TriangleCount());
    for (size_t t = 0; t < m.TriangleCount(); ++t) {
      const auto& tri = m.triangles[t];
      const Eigen::Vector3f c = (m.positions[tri[0]] + m.positions[tri[1]] + m.positions[tri[2]]) / 3.0f;
      keyed[t] = {{static_cast<int>(std::floor(c.x() / kChunkSize_m)), static_cast<int>(std::floor(c.y() / kChunkSize_m)),
                   static_cast<int>(std::floor(c.z() / kChunkSize_m))},
                  t};
      if (part.occluder != 0) keyed[t].cell = {0, 0, 0};
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) { return a.cell < b.cell; });
    std::vector<std::uint32_t> indices;
    indices.reserve(m.TriangleCount() * 3);
    GLuint vao = 0, buffers[2] = {0, 0};
    g.glGenVertexArrays(1, &vao);
    for (size_t k = 0; k < keyed.size();) {
      DrawPart d;
      d.vao = vao;
      d.views = views;
      d.material = part.material;
      d.first = static_cast<GLsizei>(indices.size());
      d.lo = d.hi = m.positions[m.triangles[keyed[k].triangle][0]];
      const auto cell = keyed[k].cell;
      for (; k < keyed.size() && keyed[k].cell == cell; ++k) {
        for (std::uint32_t i : m.triangles[keyed[k].triangle]) {
          indices.push_back(i);
          d.lo = d.lo.cwiseMin(m.positions[i]);
          d.hi = d.hi.cwiseMax(m.positions[i]);
        }
      }
      d.indices = static_cast<GLsizei>(indices.size()) - d.first;
      if (part.occluder != 0) {
        const Eigen::Vector3f pivot = grove.occluders[part.occluder - 1].pivot.cast<float>();
        const float reach = (d.lo - pivot).cwiseAbs().cwiseMax((d.hi - pivot).cwiseAbs()).norm();
        d.lo = pivot - Eigen::Vector3f::Constant(reach);
        d.hi = pivot + Eigen::Vector3f::Constant(reach);
        d.occluder = part.occluder;
      }
      parts.push_back(d);
    }
    g.glBindVertexArray(vao);
    g.glGenBuffers(2, buffers);
    g.glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    g.glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data(), GL_STATIC_DRAW);
    g.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    g.glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * 4, indices.data(), GL_STATIC_DRAW);
    g.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, position)));
    g.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, normal)));
    g.glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, uv)));
    g.glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, id)));
    for (GLuint a = 0; a < 4; ++a) g.glEnableVertexAttribArray(a);
  }
}

}  // namespace grove::sensors
