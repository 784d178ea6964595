// The OpenGL 3.3 core entry points the camera uses, loaded through OSMesaGetProcAddress so no
// libGL can shadow OSMesa's (see DEPENDENCIES.md). Internal to sensors/.
#pragma once

#define GL_GLEXT_PROTOTYPES  // declarations only, for decltype: nothing is called through them
#include <GL/gl.h>
#include <GL/glext.h>

namespace grove::sensors::gl {

// A list, a few names a line: clang-format would rewrap it badly.
// clang-format off
#define GROVE_GL_FUNCTIONS(X)                                                                     \
  X(glGetString) X(glGetError) X(glGetIntegerv) X(glViewport) X(glClearBufferfv) X(glClearBufferuiv) \
  X(glEnable) X(glDisable) X(glDepthFunc) X(glDepthMask) X(glColorMask) X(glPolygonOffset) X(glFinish)         \
  X(glGenFramebuffers) X(glBindFramebuffer) X(glFramebufferTexture2D) X(glCheckFramebufferStatus) \
  X(glDeleteFramebuffers) X(glDrawBuffers) X(glDrawBuffer) X(glReadBuffer) X(glReadPixels) X(glPixelStorei) \
  X(glGenTextures) X(glBindTexture) X(glTexImage2D) X(glTexParameteri) X(glGenerateMipmap)        \
  X(glActiveTexture) X(glDeleteTextures) X(glGenVertexArrays) X(glBindVertexArray)                \
  X(glDeleteVertexArrays) X(glGenBuffers) X(glBindBuffer) X(glBufferData) X(glDeleteBuffers)      \
  X(glVertexAttribPointer) X(glVertexAttribIPointer) X(glEnableVertexAttribArray)                 \
  X(glCreateShader) X(glShaderSource) X(glCompileShader) X(glGetShaderiv) X(glGetShaderInfoLog)   \
  X(glCreateProgram) X(glAttachShader) X(glLinkProgram) X(glGetProgramiv) X(glGetProgramInfoLog)  \
  X(glUseProgram) X(glDeleteShader) X(glDeleteProgram) X(glGetUniformLocation)                    \
  X(glUniformMatrix4fv) X(glUniform3fv) X(glUniform4fv) X(glUniform1i) X(glUniform1f) X(glUniform2f) X(glDrawElements)
// clang-format on

struct Api {
#define GROVE_GL_DECLARE(name) decltype(&::name) name = nullptr;
  GROVE_GL_FUNCTIONS(GROVE_GL_DECLARE)
#undef GROVE_GL_DECLARE
};

// Loads every entry point of the current OSMesa context; throws core::RuntimeError naming the
// first one missing.
Api Load();

}  // namespace grove::sensors::gl
