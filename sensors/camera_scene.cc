#include "sensors/camera_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "core/error.h"
#include "sensors/camera_shaders.h"

namespace grove::sensors {
namespace {

constexpr float kSky[4] = {0.62f, 0.76f, 0.92f, 1.0f};
constexpr float kAmbient = 0.35f;

Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) {
  return m.cast<float>();
}

}  // namespace

GlScene::GlScene(const scenes::Grove& grove, const CameraOptions& o) : options(o) {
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
  context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) throw core::RuntimeError("camera: OSMesa cannot create an OpenGL 3.3 core context");
  dummy.resize(4 * 4 * 4);
  if (!OSMesaMakeCurrent(context, dummy.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    throw core::RuntimeError("camera: OSMesa cannot make its context current");
  }
  g = gl::Load();
  if (g.glGetString(GL_VERSION) == nullptr)
    throw core::RuntimeError("camera: glGetString returned NULL (is libGL linked before OSMesa?)");
  for (int pushbroom = 0; pushbroom < 2; ++pushbroom) {
    for (int shading = 0; shading < 3; ++shading) {
      const std::string defines = std::string(pushbroom ? "#define PUSHBROOM\n" : "") +
                                  (shading == kAlphaTested ? "#define ALPHA_TEST\n" : "") +
                                  (shading != kSolid ? "#define TEXTURED\n" : "");
      scene_programs[pushbroom][shading] = Link(shaders::kSceneVertex, shaders::kSceneFragment, defines.c_str());
    }
  }
  shadow_program = Link(shaders::kShadowVertex, shaders::kShadowFragment);
  depth_program = Link(shaders::kShadowVertex, shaders::kShadowFragment);
  raw_programs[0] = Link(shaders::kShadowVertex, shaders::kRawFragment);
  raw_programs[1] = Link(shaders::kShadowVertex, shaders::kRawFragment, "#define ALPHA_TEST\n");
  leaf_texture = Texture(grove.leaf_atlas, GL_CLAMP_TO_EDGE, true);
  ground_texture = Texture(grove.ground_texture, GL_REPEAT, true);
  occluders = grove.occluders;
  Upload(grove);
  PrepareShadows(grove);
}

GlScene::~GlScene() {
  if (context) OSMesaDestroyContext(context);
}

int GlScene::MaxTextureSize() const {
  GLint max_size = 4096;
  g.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  return max_size;
}

std::string GlScene::Renderer() const {
  return reinterpret_cast<const char*>(g.glGetString(GL_RENDERER));
}

bool GlScene::HasError() const {
  return g.glGetError() != GL_NO_ERROR;
}

// `source` after the #version line, `defines` and, in a fragment shader, the library.
GLuint GlScene::Compile(GLenum type, const char* source, const char* defines) {
  const GLuint s = g.glCreateShader(type);
  const char* sources[4] = {"#version 330 core\n", defines, type == GL_FRAGMENT_SHADER ? shaders::kFragmentLibrary : "", source};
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

GLuint GlScene::Link(const char* vertex, const char* fragment, const char* defines) {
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

GLuint GlScene::Texture(const core::Image& image, GLint wrap, bool mipmaps) {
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

GLuint GlScene::Target2D(GLint internal, GLenum format, GLenum type, int w, int h) {
  GLuint t = 0;
  g.glGenTextures(1, &t);
  g.glBindTexture(GL_TEXTURE_2D, t);
  g.glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
  g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return t;
}

void GlScene::DrawChunk(const DrawPart& p) const {
  g.glBindVertexArray(p.vao);
  g.glDrawElements(GL_TRIANGLES, p.indices, GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(static_cast<std::uintptr_t>(p.first) * sizeof(std::uint32_t)));
}

// An orthographic view from the sun over the whole grove, for the shadow map.
void GlScene::PrepareShadows(const scenes::Grove& grove) {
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
  const Eigen::Vector3d x = (std::abs(z.z()) > 0.999 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ().cross(z)).normalized();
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

GlScene::Target GlScene::MakeTarget(int w, int h) {
  Target t;
  t.w = w, t.h = h;
  t.color_tex = Target2D(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
  t.truth_tex = Target2D(GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT, w, h);
  t.zbuffer = Target2D(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT, w, h);
  g.glGenFramebuffers(1, &t.fbo);
  g.glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.color_tex, 0);
  g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t.truth_tex, 0);
  g.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t.zbuffer, 0);
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  g.glDrawBuffers(2, buffers);
  if (g.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw core::RuntimeError("camera: framebuffer incomplete");
  }
  return t;
}

// The frustum test on a part's box.
bool GlScene::Visible(const Eigen::Matrix4f& vp, const DrawPart& p) {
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

// Draws the scene into `target` through world → clip `proj`·`view` (view: world → camera), the
// occluders posed at `time_s`, or left out; with `pushbroom`, its x instead, and no ground.
void GlScene::Draw(const Eigen::Matrix4d& proj, const Eigen::Matrix4d& view, const Target& target, double time_s,
                   bool with_occluders, const Pushbroom* pushbroom) {
  const Eigen::Matrix4f vp = ToFloat(proj * view);
  const Eigen::Matrix4f& cull = pushbroom ? pushbroom->cull : vp;
  g.glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
  g.glViewport(0, 0, target.w, target.h);
  const float one = 1.0f;
  const GLuint zero_u[4] = {0, 0, 0, 0};  // id 0, depth 0.0f
  g.glClearBufferfv(GL_COLOR, 0, kSky);
  g.glClearBufferuiv(GL_COLOR, 1, zero_u);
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
  std::vector<const DrawPart*> drawn;  // in view, in draw order
  triangles_drawn_ = 0;
  for (const DrawPart& p : parts) {
    if (p.views == (pushbroom ? DrawPart::kNotPushbroom : DrawPart::kPushbroomOnly)) continue;
    if ((p.occluder != 0 && !with_occluders) || !Visible(cull, p)) continue;
    triangles_drawn_ += p.indices / 3;
    drawn.push_back(&p);
  }
  const auto clip_from_model = [&](int occluder) {
    const Eigen::Matrix4d model =
        occluder == 0 ? Eigen::Matrix4d::Identity() : scenes::OccluderPose(occluders[occluder - 1], time_s).ToMatrix();
    return std::pair{model, Eigen::Matrix4f(ToFloat(proj * view * model))};
  };
  // The depth pre-pass: the nearest opaque surface at each pixel (leaves alpha-tested), nothing
  // shaded; then each pixel is shaded once, by the fragment at exactly that depth (GL_EQUAL: the
  // same vertex arithmetic, `invariant`), with no alpha test. Dense foliage shades each pixel
  // many times over without it. Not for the pushbroom, whose x is its own.
  const bool prepass = depth_prepass && !pushbroom;
  if (prepass) {
    g.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    g.glUseProgram(depth_program);
    g.glUniform1i(g.glGetUniformLocation(depth_program, "u_texture"), 0);
    g.glBindTexture(GL_TEXTURE_2D, leaf_texture);
    const GLint matrix = g.glGetUniformLocation(depth_program, "u_light_view_proj");
    const GLint alpha = g.glGetUniformLocation(depth_program, "u_alpha_test");
    int posed = -1, alpha_tested = -1;
    for (const DrawPart* p : drawn) {
      if (p->occluder != posed) {
        const Eigen::Matrix4f clip = clip_from_model(p->occluder).second;
        g.glUniformMatrix4fv(matrix, 1, GL_FALSE, clip.data());
        posed = p->occluder;
      }
      const int leaf = p->material == scenes::Material::kLeaf;
      if (leaf != alpha_tested) g.glUniform1i(alpha, alpha_tested = leaf);
      DrawChunk(*p);
    }
    g.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    g.glDepthFunc(GL_EQUAL);
    g.glDepthMask(GL_FALSE);
  }
  std::optional<scenes::Material> material;  // whose program, colour and texture are bound
  GLuint program = 0;
  int posed = -1;  // whose pose the bound program's model uniforms hold: 0 the grove, k occluder k
  const auto loc = [&](const char* name) { return g.glGetUniformLocation(program, name); };
  for (const DrawPart* part : drawn) {
    const DrawPart& p = *part;
    if (p.material != material) {
      const Shading shading = p.material == scenes::Material::kLeaf     ? (prepass ? kTextured : kAlphaTested)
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
      const auto [model, clip] = clip_from_model(p.occluder);
      const Eigen::Matrix4f light = light_view_proj * ToFloat(model);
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
  if (prepass) {
    g.glDepthFunc(GL_LESS);
    g.glDepthMask(GL_TRUE);
  }
}

// The target just drawn into color and truth (row 0 the image's top).
void GlScene::ReadBack(const Target& t, bool with_truth) {
  const size_t n = static_cast<size_t>(t.w) * t.h;
  color.resize(n * 4);
  g.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  g.glReadBuffer(GL_COLOR_ATTACHMENT0);
  g.glReadPixels(0, 0, t.w, t.h, GL_RGBA, GL_UNSIGNED_BYTE, color.data());
  if (!with_truth) return;
  truth.resize(2 * n);
  g.glReadBuffer(GL_COLOR_ATTACHMENT1);
  g.glReadPixels(0, 0, t.w, t.h, GL_RG_INTEGER, GL_UNSIGNED_INT, truth.data());
}

size_t GlScene::DrawRaw(const Eigen::Matrix4f& vp, const Target& target, bool alpha_test) {
  g.glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
  g.glViewport(0, 0, target.w, target.h);
  const float one = 1.0f;
  g.glClearBufferfv(GL_COLOR, 0, kSky);
  g.glClearBufferfv(GL_DEPTH, 0, &one);
  g.glEnable(GL_DEPTH_TEST);
  for (GLuint program : raw_programs) {
    g.glUseProgram(program);
    g.glUniformMatrix4fv(g.glGetUniformLocation(program, "u_light_view_proj"), 1, GL_FALSE, vp.data());
    g.glUniform1i(g.glGetUniformLocation(program, "u_texture"), 0);
  }
  g.glActiveTexture(GL_TEXTURE0);
  g.glBindTexture(GL_TEXTURE_2D, leaf_texture);
  GLuint program = 0;
  triangles_drawn_ = 0;
  for (const DrawPart& p : parts) {
    if (p.views == DrawPart::kPushbroomOnly || !Visible(vp, p)) continue;
    const GLuint wanted = raw_programs[alpha_test && p.material == scenes::Material::kLeaf];
    if (wanted != program) g.glUseProgram(program = wanted);
    DrawChunk(p);
    triangles_drawn_ += p.indices / 3;
  }
  return triangles_drawn_;
}

}  // namespace grove::sensors
