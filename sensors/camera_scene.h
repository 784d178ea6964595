// The grove on the GPU (OSMesa's llvmpipe, OpenGL 3.3 core): its meshes uploaded in chunks that are
// culled against each view on their own boxes, its textures, the sun's shadow map, and the
// framebuffers frames are drawn into and read back from. Internal to sensors/: camera.cc drives it.
#pragma once

#include "sensors/gl_api.h"  // before any other GL header: it asks for the prototypes
#include <GL/osmesa.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "scenes/grove.h"
#include "sensors/camera.h"

namespace grove::sensors {

class GlScene {
 public:
  // Creates the context (LP_NUM_THREADS from options.render_threads), compiles the shaders and
  // uploads the grove; RuntimeError when OSMesa or OpenGL refuse.
  GlScene(const scenes::Grove& grove, const CameraOptions& options);
  ~GlScene();
  GlScene(const GlScene&) = delete;
  GlScene& operator=(const GlScene&) = delete;

  // A framebuffer: a colour attachment, a truth attachment (per pixel its id and its depth's
  // float bits: one target, not two, is the cheaper write on llvmpipe) and a z-buffer.
  struct Target {
    GLuint fbo = 0, color_tex = 0, truth_tex = 0, zbuffer = 0;
    int w = 0, h = 0;
  };
  Target MakeTarget(int w, int h);

  // A pushbroom's x: NDC x = scale · (view x) + offset; culled on `cull`, clip space whose x is
  // that and whose other axes never cull.
  struct Pushbroom {
    float scale = 0.0f, offset = 0.0f;
    Eigen::Matrix4f cull;
  };
  // Draws the scene into `target` through world → clip `proj`·`view` (view: world → camera), the
  // occluders posed at `time_s`, or left out; with `pushbroom`, its x instead, and no ground.
  void Draw(const Eigen::Matrix4d& proj, const Eigen::Matrix4d& view, const Target& target, double time_s,
            bool with_occluders = true, const Pushbroom* pushbroom = nullptr);
  // The raw cost: every chunk in view, white (leaves alpha-tested when `alpha_test`), no shading;
  // returns the triangles drawn.
  size_t DrawRaw(const Eigen::Matrix4f& clip_from_world, const Target& target, bool alpha_test);
  // The target just drawn into `color` (4 a pixel) and `truth` (2 a pixel), row 0 the image's top.
  void ReadBack(const Target& t, bool with_truth);

  void Finish() const { g.glFinish(); }  // waits for the GL work issued so far
  int MaxTextureSize() const;            // GL_MAX_TEXTURE_SIZE
  std::string Renderer() const;
  bool HasError() const;  // glGetError() reports one
  size_t triangles_drawn() const { return triangles_drawn_; }

  // Draw() in one pass, every fragment shaded (the default); true: an alpha-tested depth pre-pass
  // first, then each pixel shaded once. Measured slower on llvmpipe (camera_bench vs_one_pass
  // 0.72 at 640×480: the second pass redoes the vertex and raster work, which costs more than the
  // shading it saves), and a few pixels differ where two surfaces tie in the 24-bit depth (the
  // first drawn keeps a pixel in one pass, the last in the second). Kept for the benchmark.
  bool depth_prepass = false;

  // The readback.
  std::vector<std::uint8_t> color;
  std::vector<std::uint32_t> truth;  // per pixel its id, then its depth's float bits

 private:
  // A chunk of one part's triangles (its vertex array shared with the part's other chunks).
  struct DrawPart {
    GLuint vao = 0;
    GLsizei first = 0;  // into the part's index buffer, in indices
    GLsizei indices = 0;
    Eigen::Vector3f lo, hi;  // bounding box (of every pose, for an occluder)
    scenes::Material material;
    int occluder = 0;  // 1-based into the grove's occluders; 0: static
    enum Views : std::uint8_t { kEveryView, kNotPushbroom, kPushbroomOnly } views = kEveryView;
  };
  enum Shading { kAlphaTested, kTextured, kSolid };

  GLuint Compile(GLenum type, const char* source, const char* defines);
  GLuint Link(const char* vertex, const char* fragment, const char* defines = "");
  GLuint Texture(const core::Image& image, GLint wrap, bool mipmaps);
  GLuint Target2D(GLint internal, GLenum format, GLenum type, int w, int h);
  void Upload(const scenes::Grove& grove);
  void UploadPart(const scenes::Grove& grove, const scenes::Part& part, const scenes::Mesh& m, DrawPart::Views views);
  void DrawChunk(const DrawPart& p) const;
  // An orthographic view from the sun over the whole grove, for the shadow map.
  void PrepareShadows(const scenes::Grove& grove);
  // The frustum test on a part's box.
  static bool Visible(const Eigen::Matrix4f& vp, const DrawPart& p);

  CameraOptions options;
  OSMesaContext context = nullptr;
  std::vector<unsigned char> dummy;
  gl::Api g;
  GLuint scene_programs[2][3] = {};                 // [pushbroom][Shading]
  GLuint shadow_program = 0, raw_programs[2] = {};  // [alpha-tested]
  GLuint depth_program = 0;                         // the depth pre-pass: the shadow map's shaders
  GLuint leaf_texture = 0, ground_texture = 0, shadow_texture = 0;
  GLuint shadow_fbo = 0;
  std::vector<DrawPart> parts;
  std::vector<scenes::OccluderTruth> occluders;
  size_t triangles_drawn_ = 0;
  Eigen::Matrix4f light_view_proj = Eigen::Matrix4f::Identity();
  Eigen::Vector3f sun;
  bool shadows = true;
};

}  // namespace grove::sensors
