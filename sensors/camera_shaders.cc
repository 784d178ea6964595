// The camera's GLSL sources (OpenGL 3.3 core), one string each; camera_scene.cc compiles them.
#include "sensors/camera_shaders.h"

namespace grove::sensors::shaders {

// Every fragment shader's first lines: a leaf's alpha test.
const char* const kFragmentLibrary = R"(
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
const char* const kSceneVertex = R"(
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
invariant gl_Position;  // the depth pre-pass computes it the same way: its depths are these, bit for bit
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

const char* const kSceneFragment = R"(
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
layout(location = 1) out uvec2 o_truth;  // the id, the depth's bits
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
  // A perspective w is the view's z.
  float depth = u_linear_depth != 0 ? mix(u_near_far.x, u_near_far.y, gl_FragCoord.z) : 1.0 / gl_FragCoord.w;
  o_truth = uvec2(v_id, floatBitsToUint(depth));
}
)";

const char* const kShadowVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_light_view_proj;
out vec2 v_uv;
invariant gl_Position;
void main() { gl_Position = u_light_view_proj * vec4(a_position, 1.0); v_uv = a_uv; }
)";

const char* const kShadowFragment = R"(
in vec2 v_uv;
uniform int u_alpha_test;
uniform sampler2D u_texture;
void main() {
  if (u_alpha_test != 0 && Transparent(u_texture, v_uv)) discard;
}
)";

// The raw cost's: white, with ALPHA_TEST the leaves' alpha test and nothing else.
const char* const kRawFragment = R"(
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

}  // namespace grove::sensors::shaders
