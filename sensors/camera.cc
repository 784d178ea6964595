#include "sensors/camera.h"

#include "sensors/gl_api.h"  // before any other GL header: it asks for the prototypes
#include <GL/osmesa.h>

#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"

namespace grove::sensors {
namespace {

constexpr std::array<std::string_view, 3> kPresets = {"dissertation_table_8_1", "dissertation_table_7_1", "custom"};
constexpr float kSky[4] = {0.62f, 0.76f, 0.92f, 1.0f};
constexpr float kAmbient = 0.35f;

// Every fragment shader's first lines: a leaf's alpha test.
constexpr const char* kFragmentLibrary = R"(
// The nearest texel of level 0, exactly as the LADAR tests it.
bool Transparent(sampler2D t, vec2 uv) {
  ivec2 size = textureSize(t, 0);
  ivec2 texel = clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1);
  return texelFetch(t, texel, 0).a < 0.5;
}
)";

// The scene's shaders, compiled for each way a surface is shaded (ALPHA_TEST and TEXTURED for
// leaves, TEXTURED for the ground, neither for solid colours), so that no fragment branches on
// its material; and each again with PUSHBROOM defined for the pushbroom panorama. Everything per
// vertex that can be folded into a uniform is (llvmpipe shades vertices on one thread), and the
// fragment's depth along the view axis comes from gl_FragCoord instead of a varying.
constexpr const char* kSceneVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in uint a_id;
uniform mat4 u_clip_from_model;   // projection · view · world_from_model (a swaying occluder's pose)
uniform mat4 u_light_from_model;  // the sun's orthographic clip space (its w is 1)
uniform vec3 u_sun_in_model;      // towards the sun, in the model's frame
#ifdef PUSHBROOM
uniform vec4 u_view_x_from_model;  // the view's x of a model point
uniform vec2 u_push_x;             // clip x = (scale · view x + offset) · w
#endif
out vec2 v_uv;
out vec3 v_light;
out float v_sun;  // cosine of the sun on the normal's side
flat out uint v_id;
void main() {
  vec4 p = vec4(a_position, 1.0);
  gl_Position = u_clip_from_model * p;
#ifdef PUSHBROOM
  gl_Position.x = (u_push_x.x * dot(u_view_x_from_model, p) + u_push_x.y) * gl_Position.w;
#endif
  v_light = (u_light_from_model * p).xyz * 0.5 + 0.5;
  v_sun = dot(a_normal, u_sun_in_model);
  v_uv = a_uv;
  v_id = a_id;
}
)";

constexpr const char* kSceneFragment = R"(
in vec2 v_uv;
in vec3 v_light;
in float v_sun;
flat in uint v_id;
uniform vec4 u_color;
uniform int u_shadows;
uniform int u_linear_depth;  // 1: window z is linear in view z over [near, far] (orthographic)
uniform vec2 u_near_far;
uniform sampler2D u_texture;
uniform sampler2DShadow u_shadow_map;
uniform float u_ambient;
layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_id;
layout(location = 2) out float o_depth;
void main() {
#ifdef ALPHA_TEST
  if (Transparent(u_texture, v_uv)) discard;
#endif
#ifdef TEXTURED
  vec3 base = texture(u_texture, v_uv).rgb;
#else
  vec3 base = u_color.rgb;
#endif
  // Leaves are two-sided: light the side we see. The projection flips y (image row 0 first), so
  // a face turned towards the camera is rasterised clockwise: it is the back face to GL.
  float diffuse = max(gl_FrontFacing ? -v_sun : v_sun, 0.0);
  if (u_shadows != 0) diffuse *= texture(u_shadow_map, vec3(v_light.xy, v_light.z - 0.0015));
  o_color = vec4(base * (u_ambient + (1.0 - u_ambient) * diffuse), 1.0);
  o_id = v_id;
  // A perspective w is the view's z.
  o_depth = u_linear_depth != 0 ? mix(u_near_far.x, u_near_far.y, gl_FragCoord.z) : 1.0 / gl_FragCoord.w;
}
)";

constexpr const char* kShadowVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_light_view_proj;
out vec2 v_uv;
void main() { gl_Position = u_light_view_proj * vec4(a_position, 1.0); v_uv = a_uv; }
)";

constexpr const char* kShadowFragment = R"(
in vec2 v_uv;
uniform int u_alpha_test;
uniform sampler2D u_texture;
void main() {
  if (u_alpha_test != 0 && Transparent(u_texture, v_uv)) discard;
}
)";

// The raw cost's: white, with ALPHA_TEST the leaves' alpha test and nothing else.
constexpr const char* kRawFragment = R"(
in vec2 v_uv;
uniform sampler2D u_texture;
layout(location = 0) out vec4 o_color;
void main() {
#ifdef ALPHA_TEST
  if (Transparent(u_texture, v_uv)) discard;
#endif
  o_color = vec4(1.0);
}
)";

struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  std::uint32_t id;
};

// A chunk of one part's triangles (its vertex array shared with the part's other chunks),
// culled against the view frustum on its own box.
struct DrawPart {
  GLuint vao = 0;
  GLsizei first = 0;  // into the part's index buffer, in indices
  GLsizei indices = 0;
  Eigen::Vector3f lo, hi;  // bounding box (of every pose, for an occluder)
  scenes::Material material;
  int occluder = 0;  // 1-based into the grove's occluders; 0: static
  enum Views : std::uint8_t { kEveryView, kNotPushbroom, kPushbroomOnly } views = kEveryView;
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

Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) {
  return m.cast<float>();
}

// The standard normal's quantiles at (k + ½) / n: drawing an index uniformly gives a normal
// variate to within the table's resolution (σ 0.99998 and tails to 4.3σ for n = 65536), at a
// fraction of the cost of Box–Muller for the millions of values a frame's noise needs.
std::vector<float> NormalQuantiles(int n) {
  std::vector<float> table(n);
  for (int k = 0; k < n; ++k) {
    const double p = (k + 0.5) / n;
    double z = 0.0;  // Newton on Φ(z) = p
    for (int iter = 0; iter < 60; ++iter) {
      const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
      const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
      const double step = (cdf - p) / pdf;
      z -= std::clamp(step, -1.0, 1.0);
      if (std::abs(step) < 1e-13) break;
    }
    table[k] = static_cast<float>(z);
  }
  return table;
}

// OpenCV camera frame → clip space for intrinsics (fx, fy, cx, cy, skew) on a w×h target whose
// row 0 is the image's top row (so readback needs no flip).
Eigen::Matrix4d Projection(double fx, double fy, double cx, double cy, double skew, int w, int h, double n, double f) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * fx / w;
  p(0, 1) = 2.0 * skew / w;
  p(0, 2) = (2.0 * cx + 1.0) / w - 1.0;
  p(1, 1) = 2.0 * fy / h;
  p(1, 2) = (2.0 * cy + 1.0) / h - 1.0;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p;
}

}  // namespace

void CameraOptions::ApplyPreset() {
  if (preset == "dissertation_table_8_1") intrinsics = core::CameraModel::DissertationTable8_1();
  if (preset == "dissertation_table_7_1") intrinsics = core::CameraModel::DissertationTable7_1();
}

void CameraOptions::Visit(core::FieldVisitor& v) {
  v.Choice("preset", preset, kPresets);
  if (v.Reading()) ApplyPreset();
  core::CameraModel& m = intrinsics;
  v.Integer("width", m.width, 1, 8192);
  v.Integer("height", m.height, 1, 8192);
  v.Real("fx", m.fx, 1.0, 1e5);
  v.Real("fy", m.fy, 1.0, 1e5);
  v.Real("cx", m.cx, -1e5, 1e5);
  v.Real("cy", m.cy, -1e5, 1e5);
  v.Require(m.cx >= 0.0 && m.cx <= m.width, "cx", "the principal point must lie inside the image: cx in [0, width]");
  v.Require(m.cy >= 0.0 && m.cy <= m.height, "cy", "the principal point must lie inside the image: cy in [0, height]");
  v.Real("skew", m.skew, -1e4, 1e4);
  v.Real("k1", m.distortion[0], -10.0, 10.0);
  v.Real("k2", m.distortion[1], -10.0, 10.0);
  v.Real("p1", m.distortion[2], -1.0, 1.0);
  v.Real("p2", m.distortion[3], -1.0, 1.0);
  v.Real("k3", m.distortion[4], -10.0, 10.0);
  v.Real("image_noise_sigma", image_noise_sigma, 0.0, 100.0);
  v.Real("exposure_gain", exposure_gain, 0.01, 100.0);
  v.Boolean("auto_exposure", auto_exposure);
  v.Real("target_mean_level", target_mean_level, 1.0, 254.0);
  v.Real("fps", fps, 0.01, 1000.0);
  v.Real("exposure_s", exposure_s, 0.0, 1.0);
  v.Boolean("motion_blur", motion_blur);
  v.Integer("blur_samples", blur_samples, 2, 64);
  v.Integer("render_threads", render_threads, 0, 64);
  v.Real("oversample", oversample, 1.0, 4.0);
  v.Real("near_m", near_m, 0.001, 10.0);
  v.Real("far_m", far_m, 1.0, 100000.0);
  v.Require(far_m > near_m, "far_m", "far_m must exceed near_m");
  v.Integer("shadow_map_size", shadow_map_size, 256, 8192);
}

void CameraOptions::Validate() const {
  core::ValidateOptions(*this, "sensors.camera");
}

// ---------------------------------------------------------------------------------------------

struct CameraRenderer::Impl {
  CameraOptions options;
  core::CameraModel model;
  OSMesaContext context = nullptr;
  std::vector<unsigned char> dummy;
  gl::Api g;
  enum Shading { kAlphaTested, kTextured, kSolid };
  GLuint scene_programs[2][3] = {};                 // [pushbroom][Shading]
  GLuint shadow_program = 0, raw_programs[2] = {};  // [alpha-tested]
  GLuint leaf_texture = 0, ground_texture = 0, shadow_texture = 0;
  GLuint shadow_fbo = 0;
  // A framebuffer: colour, id and depth attachments and a z-buffer.
  struct Target {
    GLuint fbo = 0, color_tex = 0, id_tex = 0, depth_tex = 0, zbuffer = 0;
    int w = 0, h = 0;
  };
  Target frame_target;     // rw × rh, the perspective frames'
  Target panorama_target;  // made on the first panorama strip
  std::vector<DrawPart> parts;
  std::vector<scenes::OccluderTruth> occluders;
  size_t triangles_drawn = 0;
  Eigen::Matrix4f light_view_proj = Eigen::Matrix4f::Identity();
  Eigen::Vector3f sun;
  bool shadows = true;
  // The undistorted render target and, when the lens distorts, where each delivered pixel's
  // ray falls in it.
  int rw = 0, rh = 0;
  double rfx = 0, rfy = 0, rcx = 0, rcy = 0, rskew = 0;
  // Where a delivered pixel's truth and colour come from in the target: depth and id from the
  // sample nearest its ray, never blended; colour bilinear in the 2 × 2 block at `corner`.
  struct Tap {
    std::uint32_t nearest, corner;
    float fx, fy;  // weights of the block's right column and lower row
  };
  std::vector<Tap> taps;            // per delivered pixel, rows top to bottom
  std::vector<float> normal_table;  // N(0, 1) quantiles at (k + ½) / 65536, for image noise
  int threads = 1;                  // for the CPU side: remap and noise
  // Readback buffers.
  std::vector<std::uint8_t> color;
  std::vector<std::uint32_t> ids;
  std::vector<float> depth;

  // `source` after the #version line, `defines` and, in a fragment shader, the library.
  GLuint Compile(GLenum type, const char* source, const char* defines) {
    const GLuint s = g.glCreateShader(type);
    const char* sources[4] = {"#version 330 core\n", defines, type == GL_FRAGMENT_SHADER ? kFragmentLibrary : "", source};
    g.glShaderSource(s, 4, sources, nullptr);
    g.glCompileShader(s);
    GLint ok = 0;
    g.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048];
      g.glGetShaderInfoLog(s, sizeof(log), nullptr, log);
      throw core::RuntimeError(std::string("camera shader: ") + log);
    }
    return s;
  }

  GLuint Link(const char* vertex, const char* fragment, const char* defines = "") {
    const GLuint p = g.glCreateProgram();
    const GLuint vs = Compile(GL_VERTEX_SHADER, vertex, defines), fs = Compile(GL_FRAGMENT_SHADER, fragment, defines);
    g.glAttachShader(p, vs);
    g.glAttachShader(p, fs);
    g.glLinkProgram(p);
    g.glDeleteShader(vs);
    g.glDeleteShader(fs);
    GLint ok = 0;
    g.glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048];
      g.glGetProgramInfoLog(p, sizeof(log), nullptr, log);
      throw core::RuntimeError(std::string("camera program: ") + log);
    }
    return p;
  }

  GLuint Texture(const core::Image& image, GLint wrap, bool mipmaps) {
    GLuint t = 0;
    g.glGenTextures(1, &t);
    g.glBindTexture(GL_TEXTURE_2D, t);
    g.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const GLenum format = image.channels == 4 ? GL_RGBA : GL_RGB;
    g.glTexImage2D(GL_TEXTURE_2D, 0, image.channels == 4 ? GL_RGBA8 : GL_RGB8, image.width, image.height, 0, format,
                   GL_UNSIGNED_BYTE, image.data.data());
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    if (mipmaps) g.glGenerateMipmap(GL_TEXTURE_2D);
    return t;
  }

  GLuint Target2D(GLint internal, GLenum format, GLenum type, int w, int h) {
    GLuint t = 0;
    g.glGenTextures(1, &t);
    g.glBindTexture(GL_TEXTURE_2D, t);
    g.glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return t;
  }

  void Upload(const scenes::Grove& grove) {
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

  void UploadPart(const scenes::Grove& grove, const scenes::Part& part, const scenes::Mesh& m, DrawPart::Views views) {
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

  void DrawChunk(const DrawPart& p) const {
    g.glBindVertexArray(p.vao);
    g.glDrawElements(GL_TRIANGLES, p.indices, GL_UNSIGNED_INT,
                     reinterpret_cast<void*>(static_cast<std::uintptr_t>(p.first) * sizeof(std::uint32_t)));
  }

  // An orthographic view from the sun over the whole grove, for the shadow map.
  void PrepareShadows(const scenes::Grove& grove) {
    const scenes::LightOptions& light = grove.options.light;
    const Eigen::Vector3d to_sun = light.ToSun();
    sun = to_sun.cast<float>();
    shadows = light.shadows && light.sun_elevation_deg > 0.0;
    Eigen::Vector3f lo = parts.empty() ? Eigen::Vector3f::Zero() : parts[0].lo, hi = parts.empty() ? lo : parts[0].hi;
    for (const DrawPart& p : parts) {
      if (p.material == scenes::Material::kGround || p.occluder != 0) continue;  // they only receive shadows
      lo = lo.cwiseMin(p.lo);
      hi = hi.cwiseMax(p.hi);
    }
    lo.z() = std::min(lo.z(), 0.0f);
    const Eigen::Vector3d center = (0.5 * (lo + hi)).cast<double>();
    const double radius = 0.5 * (hi - lo).cast<double>().norm() + 1.0;
    // Light frame: z towards the sun, x horizontal.
    const Eigen::Vector3d z = to_sun;
    const Eigen::Vector3d x =
        (std::abs(z.z()) > 0.999 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ().cross(z)).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.block<1, 3>(0, 0) = x.transpose();
    view.block<1, 3>(1, 0) = y.transpose();
    view.block<1, 3>(2, 0) = z.transpose();
    view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * center;
    Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
    ortho(0, 0) = ortho(1, 1) = 1.0 / radius;
    ortho(2, 2) = -1.0 / radius;  // nearer the sun = smaller depth
    light_view_proj = ToFloat(ortho * view);
    if (!shadows) return;
    const int size = options.shadow_map_size;
    shadow_texture = Target2D(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT, size, size);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    g.glGenFramebuffers(1, &shadow_fbo);
    g.glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
    g.glDrawBuffer(GL_NONE);
    g.glReadBuffer(GL_NONE);
    if (g.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw core::RuntimeError("camera: shadow framebuffer incomplete");
    }
    g.glViewport(0, 0, size, size);
    const float one = 1.0f;
    g.glClearBufferfv(GL_DEPTH, 0, &one);
    g.glEnable(GL_DEPTH_TEST);
    g.glDepthFunc(GL_LESS);
    g.glEnable(GL_POLYGON_OFFSET_FILL);
    g.glPolygonOffset(1.5f, 2.0f);
    g.glUseProgram(shadow_program);
    g.glUniformMatrix4fv(g.glGetUniformLocation(shadow_program, "u_light_view_proj"), 1, GL_FALSE, light_view_proj.data());
    g.glUniform1i(g.glGetUniformLocation(shadow_program, "u_texture"), 0);
    g.glActiveTexture(GL_TEXTURE0);
    g.glBindTexture(GL_TEXTURE_2D, leaf_texture);
    for (const DrawPart& p : parts) {
      // The map is drawn once: the ground and the swaying occluders receive shadows, never cast them.
      if (p.material == scenes::Material::kGround || p.occluder != 0) continue;
      g.glUniform1i(g.glGetUniformLocation(shadow_program, "u_alpha_test"), p.material == scenes::Material::kLeaf);
      DrawChunk(p);
    }
    g.glDisable(GL_POLYGON_OFFSET_FILL);
    g.glFinish();
  }

  // The undistorted target that covers every delivered pixel's ray, and each pixel's taps in it.
  void PlanTarget() {
    const size_t pixels = static_cast<size_t>(model.width) * model.height;
    std::vector<Eigen::Vector2f> at(pixels);  // where each delivered pixel's ray falls in the target
    if (!model.HasDistortion()) {
      rw = std::max(model.width, 2);  // at least 2 × 2, for the bilinear taps
      rh = std::max(model.height, 2);
      rfx = model.fx, rfy = model.fy, rcx = model.cx, rcy = model.cy, rskew = model.skew;
      for (size_t i = 0; i < pixels; ++i) at[i] = Eigen::Vector2f(i % model.width, i / model.width);
    } else {
      double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
      std::vector<Eigen::Vector2d> undistorted(pixels);
      for (int v = 0; v < model.height; ++v) {
        for (int u = 0; u < model.width; ++u) {
          const std::optional<Eigen::Vector2d> x = model.Undistort(model.PixelToNormalized(Eigen::Vector2d(u, v)));
          if (!x)
            throw core::RuntimeError("camera: the lens model cannot be inverted at pixel (" + std::to_string(u) + ", " +
                                     std::to_string(v) + ")");
          undistorted[static_cast<size_t>(v) * model.width + u] = *x;
          x0 = std::min(x0, x->x()), x1 = std::max(x1, x->x());
          y0 = std::min(y0, x->y()), y1 = std::max(y1, x->y());
        }
      }
      double scale = options.oversample;
      GLint max_size = 4096;
      g.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
      max_size = std::min(max_size, 8192);
      const double need = std::max((x1 - x0) * model.fx, (y1 - y0) * model.fy) + 8.0;
      scale = std::min(scale, (max_size - 8.0) / need);  // the target must fit the GL size limit
      rfx = scale * model.fx;
      rfy = scale * model.fy;
      rskew = 0.0;
      rcx = -x0 * rfx + 2.0;
      rcy = -y0 * rfy + 2.0;
      rw = static_cast<int>(std::ceil((x1 - x0) * rfx)) + 5;
      rh = static_cast<int>(std::ceil((y1 - y0) * rfy)) + 5;
      for (size_t i = 0; i < pixels; ++i) {
        at[i] = Eigen::Vector2f(static_cast<float>(rfx * undistorted[i].x() + rcx),
                                static_cast<float>(rfy * undistorted[i].y() + rcy));
      }
    }
    taps.resize(pixels);
    for (size_t i = 0; i < pixels; ++i) {
      const float x = at[i].x(), y = at[i].y();
      const int nx = std::clamp(static_cast<int>(std::lround(x)), 0, rw - 1);
      const int ny = std::clamp(static_cast<int>(std::lround(y)), 0, rh - 1);
      const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, rw - 2);
      const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, rh - 2);
      taps[i] = {static_cast<std::uint32_t>(ny * rw + nx), static_cast<std::uint32_t>(y0 * rw + x0),
                 std::clamp(x - x0, 0.0f, 1.0f), std::clamp(y - y0, 0.0f, 1.0f)};
    }
  }

  Target MakeTarget(int w, int h) {
    Target t;
    t.w = w, t.h = h;
    t.color_tex = Target2D(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
    t.id_tex = Target2D(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, w, h);
    t.depth_tex = Target2D(GL_R32F, GL_RED, GL_FLOAT, w, h);
    t.zbuffer = Target2D(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT, w, h);
    g.glGenFramebuffers(1, &t.fbo);
    g.glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.color_tex, 0);
    g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t.id_tex, 0);
    g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, t.depth_tex, 0);
    g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t.zbuffer, 0);
    const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    g.glDrawBuffers(3, buffers);
    if (g.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw core::RuntimeError("camera: framebuffer incomplete");
    }
    return t;
  }

  // The frustum test on a part's box.
  static bool Visible(const Eigen::Matrix4f& vp, const DrawPart& p) {
    // Outside when all 8 corners lie beyond one clip plane.
    for (int plane = 0; plane < 6; ++plane) {
      const int axis = plane / 2;
      const float sign = plane % 2 ? -1.0f : 1.0f;
      bool all_out = true;
      for (int c = 0; c < 8 && all_out; ++c) {
        const Eigen::Vector4f corner((c & 1 ? p.hi : p.lo).x(), (c & 2 ? p.hi : p.lo).y(), (c & 4 ? p.hi : p.lo).z(), 1.0f);
        const Eigen::Vector4f clip = vp * corner;
        all_out = sign * clip[axis] > clip.w();
      }
      if (all_out) return false;
    }
    return true;
  }

  // A pushbroom's x: NDC x = scale · (view x) + offset; culled on `cull`, clip space whose x is
  // that and whose other axes never cull.
  struct Pushbroom {
    float scale = 0.0f, offset = 0.0f;
    Eigen::Matrix4f cull;
  };

  // Draws the scene into `target` through world → clip `proj`·`view` (view: world → camera), the
  // occluders posed at `time_s`, or left out; with `pushbroom`, its x instead, and no ground.
  void Draw(const Eigen::Matrix4d& proj, const Eigen::Matrix4d& view, const Target& target, double time_s,
            bool with_occluders = true, const Pushbroom* pushbroom = nullptr) {
    const Eigen::Matrix4f vp = ToFloat(proj * view);
    const Eigen::Matrix4f& cull = pushbroom ? pushbroom->cull : vp;
    g.glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
    g.glViewport(0, 0, target.w, target.h);
    const float one = 1.0f, zero_f[4] = {0, 0, 0, 0};
    const GLuint zero_u[4] = {0, 0, 0, 0};
    g.glClearBufferfv(GL_COLOR, 0, kSky);
    g.glClearBufferuiv(GL_COLOR, 1, zero_u);
    g.glClearBufferfv(GL_COLOR, 2, zero_f);
    g.glClearBufferfv(GL_DEPTH, 0, &one);
    g.glEnable(GL_DEPTH_TEST);
    g.glDepthFunc(GL_LESS);
    // Uniforms that hold for the whole view, in each program; the rest as the draw goes.
    for (GLuint program : scene_programs[pushbroom != nullptr]) {
      g.glUseProgram(program);
      const auto loc = [&](const char* name) { return g.glGetUniformLocation(program, name); };
      if (pushbroom) g.glUniform2f(loc("u_push_x"), pushbroom->scale, pushbroom->offset);
      g.glUniform1f(loc("u_ambient"), kAmbient);
      g.glUniform1i(loc("u_shadows"), shadows ? 1 : 0);
      g.glUniform1i(loc("u_linear_depth"), proj(3, 3) != 0.0);
      g.glUniform2f(loc("u_near_far"), static_cast<float>(options.near_m), static_cast<float>(options.far_m));
      g.glUniform1i(loc("u_texture"), 0);
      g.glUniform1i(loc("u_shadow_map"), 1);
    }
    g.glActiveTexture(GL_TEXTURE1);
    g.glBindTexture(GL_TEXTURE_2D, shadow_texture);
    g.glActiveTexture(GL_TEXTURE0);
    std::optional<scenes::Material> material;  // whose program, colour and texture are bound
    GLuint program = 0;
    int posed = -1;  // whose pose the bound program's model uniforms hold: 0 the grove, k occluder k
    const auto loc = [&](const char* name) { return g.glGetUniformLocation(program, name); };
    triangles_drawn = 0;
    for (const DrawPart& p : parts) {
      if (p.views == (pushbroom ? DrawPart::kNotPushbroom : DrawPart::kPushbroomOnly)) continue;
      if ((p.occluder != 0 && !with_occluders) || !Visible(cull, p)) continue;
      triangles_drawn += p.indices / 3;
      if (p.material != material) {
        const Shading shading = p.material == scenes::Material::kLeaf     ? kAlphaTested
                                : p.material == scenes::Material::kGround ? kTextured
                                                                          : kSolid;
        if (scene_programs[pushbroom != nullptr][shading] != program) {
          program = scene_programs[pushbroom != nullptr][shading];
          g.glUseProgram(program);
          posed = -1;
        }
        float color[4] = {1, 1, 1, 1};
        switch (p.material) {
          case scenes::Material::kGround:
            g.glBindTexture(GL_TEXTURE_2D, ground_texture);
            break;
          case scenes::Material::kLeaf:
            g.glBindTexture(GL_TEXTURE_2D, leaf_texture);
            break;
          case scenes::Material::kTrunk:
            color[0] = 0.33f, color[1] = 0.24f, color[2] = 0.16f;
            break;
          case scenes::Material::kRipeFruit:
            color[0] = 0.95f, color[1] = 0.45f, color[2] = 0.04f;
            break;
          case scenes::Material::kUnripeFruit:
            color[0] = 0.30f, color[1] = 0.50f, color[2] = 0.08f;
            break;
          case scenes::Material::kEnvelope:
            color[0] = 0.18f, color[1] = 0.38f, color[2] = 0.11f;
            break;
        }
        if (shading == kSolid) g.glUniform4fv(loc("u_color"), 1, color);
        material = p.material;
      }
      if (p.occluder != posed) {
        const Eigen::Matrix4d model =
            p.occluder == 0 ? Eigen::Matrix4d::Identity() : scenes::OccluderPose(occluders[p.occluder - 1], time_s).ToMatrix();
        const Eigen::Matrix4f clip = ToFloat(proj * view * model), light = light_view_proj * ToFloat(model);
        const Eigen::Vector3f sun_in_model = ToFloat(model).topLeftCorner<3, 3>().transpose() * sun;
        g.glUniformMatrix4fv(loc("u_clip_from_model"), 1, GL_FALSE, clip.data());
        g.glUniformMatrix4fv(loc("u_light_from_model"), 1, GL_FALSE, light.data());
        g.glUniform3fv(loc("u_sun_in_model"), 1, sun_in_model.data());
        if (pushbroom) {
          const Eigen::Vector4f view_x = ToFloat(view * model).row(0).transpose();
          g.glUniform4fv(loc("u_view_x_from_model"), 1, view_x.data());
        }
        posed = p.occluder;
      }
      DrawChunk(p);
    }
  }

  // The target just drawn into color, ids and depth (w·h each, row 0 the image's top).
  void ReadBack(const Target& t, bool with_truth) {
    const size_t n = static_cast<size_t>(t.w) * t.h;
    color.resize(n * 4);
    g.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    g.glReadBuffer(GL_COLOR_ATTACHMENT0);
    g.glReadPixels(0, 0, t.w, t.h, GL_RGBA, GL_UNSIGNED_BYTE, color.data());
    if (!with_truth) return;
    ids.resize(n);
    depth.resize(n);
    g.glReadBuffer(GL_COLOR_ATTACHMENT1);
    g.glReadPixels(0, 0, t.w, t.h, GL_RED_INTEGER, GL_UNSIGNED_INT, ids.data());
    g.glReadBuffer(GL_COLOR_ATTACHMENT2);
    g.glReadPixels(0, 0, t.w, t.h, GL_RED, GL_FLOAT, depth.data());
  }

  // The delivered frame from the target just read back, its colour `rgba` (the readback, or the
  // mean over a blurred exposure): through the taps, then exposure and grey-level noise.
  template <typename T>
  void Deliver(const T* rgba, std::uint64_t seed, std::uint64_t frame_index, CameraFrame& frame) const {
    const int w = model.width, h = model.height;
    const size_t down = 4 * static_cast<size_t>(rw);
    const auto clean = [&](const Tap& t, int c) {
      const size_t a = 4 * static_cast<size_t>(t.corner) + c, b = a + down;
      return (static_cast<float>(rgba[a]) * (1 - t.fx) + static_cast<float>(rgba[a + 4]) * t.fx) * (1 - t.fy) +
             (static_cast<float>(rgba[b]) * (1 - t.fx) + static_cast<float>(rgba[b + 4]) * t.fx) * t.fy;
    };
    double gain = options.exposure_gain;
    if (options.auto_exposure) {  // row sums, added in row order: the same mean for any thread count
      std::vector<double> row_sum(h, 0.0);
      core::ParallelFor(static_cast<size_t>(h), 16, threads, [&](size_t row_begin, size_t row_end) {
        for (size_t v = row_begin; v < row_end; ++v) {
          for (size_t i = v * w; i < (v + 1) * w; ++i) {
            for (int c = 0; c < 3; ++c) row_sum[v] += clean(taps[i], c);
          }
        }
      });
      double mean = 0.0;
      for (double s : row_sum) mean += s;
      mean /= 3.0 * w * h;
      gain *= std::clamp(options.target_mean_level / std::max(mean, 1.0), 0.25, 4.0);
    }
    // One random stream per image row, so any thread count gives the same bytes.
    const double sigma = options.image_noise_sigma;
    const std::uint64_t key = core::Rng::StreamKey(seed, "sensors.camera");
    const float* normals = normal_table.data();
    core::ParallelFor(static_cast<size_t>(h), 16, threads, [&](size_t row_begin, size_t row_end) {
      for (size_t v = row_begin; v < row_end; ++v) {
        core::Rng rng = core::Rng::Stream(key, frame_index * static_cast<std::uint64_t>(h) + v);
        for (size_t i = v * w; i < (v + 1) * w; ++i) {
          const Tap& t = taps[i];
          frame.depth_m[i] = depth[t.nearest];
          frame.ids[i] = ids[t.nearest];
          const std::uint64_t bits = sigma > 0.0 ? rng.NextU64() : 0;
          for (int c = 0; c < 3; ++c) {
            const double z = sigma > 0.0 ? normals[(bits >> (16 * c)) & 0xffff] : 0.0;
            // Rounded half away from zero as std::lround, without its library call.
            const double level = std::clamp(gain * clean(t, c) + sigma * z, 0.0, 255.0);
            frame.rgb.data[3 * i + c] = static_cast<std::uint8_t>(level + 0.5);
          }
        }
      }
    });
  }

  // A frame pose's view and the perspective projection of the render target.
  Eigen::Matrix4d FrameProjection() const { return Projection(rfx, rfy, rcx, rcy, rskew, rw, rh, options.near_m, options.far_m); }
};

CameraRenderer::CameraRenderer(const scenes::Grove& grove, const CameraOptions& options) : impl_(std::make_unique<Impl>()) {
  options.Validate();
  Impl& m = *impl_;
  m.options = options;
  m.model = options.intrinsics;
  if (options.render_threads > 0) {  // read by llvmpipe when the context is created
    ::setenv("LP_NUM_THREADS", std::to_string(options.render_threads).c_str(), 1);
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  m.context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!m.context) throw core::RuntimeError("camera: OSMesa cannot create an OpenGL 3.3 core context");
  m.dummy.resize(4 * 4 * 4);
  if (!OSMesaMakeCurrent(m.context, m.dummy.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    throw core::RuntimeError("camera: OSMesa cannot make its context current");
  }
  m.g = gl::Load();
  m.threads = core::ResolveThreads(options.render_threads);
  m.normal_table = NormalQuantiles(1 << 16);
  if (m.g.glGetString(GL_VERSION) == nullptr)
    throw core::RuntimeError("camera: glGetString returned NULL (is libGL linked before OSMesa?)");
  for (int pushbroom = 0; pushbroom < 2; ++pushbroom) {
    for (int shading = 0; shading < 3; ++shading) {
      const std::string defines = std::string(pushbroom ? "#define PUSHBROOM\n" : "") +
                                  (shading == Impl::kAlphaTested ? "#define ALPHA_TEST\n" : "") +
                                  (shading != Impl::kSolid ? "#define TEXTURED\n" : "");
      m.scene_programs[pushbroom][shading] = m.Link(kSceneVertex, kSceneFragment, defines.c_str());
    }
  }
  m.shadow_program = m.Link(kShadowVertex, kShadowFragment);
  m.raw_programs[0] = m.Link(kShadowVertex, kRawFragment);
  m.raw_programs[1] = m.Link(kShadowVertex, kRawFragment, "#define ALPHA_TEST\n");
  m.leaf_texture = m.Texture(grove.leaf_atlas, GL_CLAMP_TO_EDGE, true);
  m.ground_texture = m.Texture(grove.ground_texture, GL_REPEAT, true);
  m.occluders = grove.occluders;
  m.Upload(grove);
  m.PrepareShadows(grove);
  m.PlanTarget();
  m.frame_target = m.MakeTarget(m.rw, m.rh);
  if (m.g.glGetError() != GL_NO_ERROR) throw core::RuntimeError("camera: OpenGL reported an error while setting up");
}

CameraRenderer::~CameraRenderer() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

const core::CameraModel& CameraRenderer::model() const {
  return impl_->model;
}

size_t CameraRenderer::last_triangles_drawn() const {
  return impl_->triangles_drawn;
}

std::string CameraRenderer::gl_renderer() const {
  return reinterpret_cast<const char*>(impl_->g.glGetString(GL_RENDERER));
}

CameraFrame CameraRenderer::Render(const core::Rigid3d& world_from_camera, std::uint64_t seed, std::uint64_t frame_index,
                                   std::span<const core::Rigid3d> exposure_poses, double time_s) {
  Impl& m = *impl_;
  const int w = m.model.width, h = m.model.height;
  const size_t rpixels = static_cast<size_t>(m.rw) * m.rh;
  // With motion blur the colour is the mean of renders over the exposure; depth and ids come
  // from the frame's own pose.
  const bool blur = m.options.motion_blur && exposure_poses.size() >= 2;
  std::vector<float> blurred;
  if (blur) {
    blurred.assign(rpixels * 4, 0.0f);
    for (const core::Rigid3d& pose : exposure_poses) {
      m.Draw(m.FrameProjection(), pose.Inverse().ToMatrix(), m.frame_target, time_s);
      m.ReadBack(m.frame_target, false);
      for (size_t i = 0; i < rpixels * 4; ++i) blurred[i] += m.color[i];
    }
    for (float& v : blurred) v /= static_cast<float>(exposure_poses.size());
  }
  m.Draw(m.FrameProjection(), world_from_camera.Inverse().ToMatrix(), m.frame_target, time_s);
  m.ReadBack(m.frame_target, true);
  CameraFrame frame;
  frame.rgb = core::Image::Make(w, h, 3);
  frame.depth_m.resize(static_cast<size_t>(w) * h);
  frame.ids.resize(frame.depth_m.size());
  if (blur) {
    m.Deliver(blurred.data(), seed, frame_index, frame);
  } else {
    m.Deliver(m.color.data(), seed, frame_index, frame);
  }
  return frame;
}

CameraFrame CameraRenderer::RenderPanorama(const core::PanoramaView& view) {
  Impl& m = *impl_;
  GLint max_size = 4096;
  m.g.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  const int strip = std::min<int>(max_size, 4096);
  if (view.height > strip) {
    throw core::RuntimeError("camera: a panorama may be at most " + std::to_string(strip) + " px high");
  }
  const int sw = std::min(view.width, strip);
  if (m.panorama_target.w != sw || m.panorama_target.h != view.height) m.panorama_target = m.MakeTarget(sw, view.height);
  CameraFrame frame;
  frame.rgb = core::Image::Make(view.width, view.height, 3);
  frame.depth_m.assign(static_cast<size_t>(view.width) * view.height, 0.0f);
  frame.ids.assign(frame.depth_m.size(), 0);
  const Eigen::Matrix4d world_to_view = view.world_from_view.Inverse().ToMatrix();
  const double s = view.px_per_m, n = m.options.near_m, f = m.options.far_m, h = view.height;
  for (int c0 = 0; c0 < view.width; c0 += sw) {
    // The strip's columns [c0, c0 + sw): NDC x = 2 (x − xa)/(xb − xa) − 1; row 0 (NDC y = −1) the top.
    const double xa = view.x0_m + c0 / s, xb = view.x0_m + (c0 + sw) / s;
    Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
    proj(0, 0) = 2.0 / (xb - xa), proj(0, 3) = -(xb + xa) / (xb - xa);
    Impl::Pushbroom push;
    if (view.pushbroom()) {  // NDC y = 2 s (y d / z − y0)/h − 1, perspective depth
      proj(1, 1) = 2.0 * s * view.depth_m / h, proj(1, 2) = -(2.0 * s * view.y0_m + h) / h;
      proj(2, 2) = (f + n) / (f - n), proj(2, 3) = -2.0 * f * n / (f - n);
      proj(3, 2) = 1.0;
      push.scale = static_cast<float>(proj(0, 0)), push.offset = static_cast<float>(proj(0, 3));
      Eigen::Matrix4d cull = Eigen::Matrix4d::Zero();
      cull.row(0) = proj.row(0);
      cull(3, 3) = 1.0;
      push.cull = ToFloat(cull * world_to_view);
    } else {  // NDC y = 2 s (y − y0)/h − 1, depth linear
      proj(1, 1) = 2.0 * s / h, proj(1, 3) = -(2.0 * s * view.y0_m + h) / h;
      proj(2, 2) = 2.0 / (f - n), proj(2, 3) = -(f + n) / (f - n);
      proj(3, 3) = 1.0;
    }
    m.Draw(proj, world_to_view, m.panorama_target, 0.0, false, view.pushbroom() ? &push : nullptr);
    m.ReadBack(m.panorama_target, true);
    const int cols = std::min(sw, view.width - c0);
    for (int v = 0; v < view.height; ++v) {
      for (int u = 0; u < cols; ++u) {
        const size_t from = static_cast<size_t>(v) * sw + u, to = static_cast<size_t>(v) * view.width + c0 + u;
        for (int c = 0; c < 3; ++c) {
          const double level = m.options.exposure_gain * m.color[4 * from + c];
          frame.rgb.data[3 * to + c] = static_cast<std::uint8_t>(std::clamp(std::lround(level), 0L, 255L));
        }
        frame.depth_m[to] = m.depth[from];
        frame.ids[to] = m.ids[from];
      }
    }
  }
  return frame;
}

size_t CameraRenderer::RenderRaw(const core::Rigid3d& world_from_camera, bool alpha_test) {
  Impl& m = *impl_;
  const Eigen::Matrix4f vp = ToFloat(m.FrameProjection() * world_from_camera.Inverse().ToMatrix());
  m.g.glBindFramebuffer(GL_FRAMEBUFFER, m.frame_target.fbo);
  m.g.glViewport(0, 0, m.rw, m.rh);
  const float one = 1.0f;
  m.g.glClearBufferfv(GL_COLOR, 0, kSky);
  m.g.glClearBufferfv(GL_DEPTH, 0, &one);
  m.g.glEnable(GL_DEPTH_TEST);
  for (GLuint program : m.raw_programs) {
    m.g.glUseProgram(program);
    m.g.glUniformMatrix4fv(m.g.glGetUniformLocation(program, "u_light_view_proj"), 1, GL_FALSE, vp.data());
    m.g.glUniform1i(m.g.glGetUniformLocation(program, "u_texture"), 0);
  }
  m.g.glActiveTexture(GL_TEXTURE0);
  m.g.glBindTexture(GL_TEXTURE_2D, m.leaf_texture);
  GLuint program = 0;
  m.triangles_drawn = 0;
  for (const DrawPart& p : m.parts) {
    if (p.views == DrawPart::kPushbroomOnly || !Impl::Visible(vp, p)) continue;
    const GLuint wanted = m.raw_programs[alpha_test && p.material == scenes::Material::kLeaf];
    if (wanted != program) m.g.glUseProgram(program = wanted);
    m.DrawChunk(p);
    m.triangles_drawn += p.indices / 3;
  }
  m.ReadBack(m.frame_target, false);
  return m.triangles_drawn;
}

core::Image DepthToMillimetres(const std::vector<float>& depth_m, int width, int height) {
  core::Image image = core::Image::Make(width, height, 1, 16);
  auto* out = reinterpret_cast<std::uint16_t*>(image.data.data());
  for (size_t i = 0; i < depth_m.size(); ++i) {
    const double mm = std::round(static_cast<double>(depth_m[i]) * 1000.0);
    out[i] = depth_m[i] > 0.0f ? static_cast<std::uint16_t>(std::clamp(mm, 1.0, 65535.0)) : 0;
  }
  return image;
}

core::Image IdsToRgba(const std::vector<std::uint32_t>& ids, int width, int height) {
  core::Image image = core::Image::Make(width, height, 4);
  for (size_t i = 0; i < ids.size(); ++i) {
    for (int b = 0; b < 4; ++b) image.data[4 * i + b] = static_cast<std::uint8_t>(ids[i] >> (8 * b));
  }
  return image;
}

std::uint32_t IdFromRgba(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) | (static_cast<std::uint32_t>(p[2]) << 16) |
         (static_cast<std::uint32_t>(p[3]) << 24);
}

}  // namespace grove::sensors
