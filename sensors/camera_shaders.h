// The camera's GLSL sources (OpenGL 3.3 core): the scene's shaders for each way a surface is
// shaded, the sun's shadow map, and the raw-cost pass. Internal to sensors/.
#pragma once

namespace grove::sensors::shaders {

extern const char* const kFragmentLibrary;  // every fragment shader's first lines: a leaf's alpha test
extern const char* const kSceneVertex;      // ALPHA_TEST, TEXTURED and PUSHBROOM select the variant
extern const char* const kSceneFragment;
extern const char* const kShadowVertex;  // also the raw pass's
extern const char* const kShadowFragment;
extern const char* const kRawFragment;

}  // namespace grove::sensors::shaders
