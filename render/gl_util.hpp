#pragma once
// Internal to render/: OpenGL 3.3 core helpers (shader programs, meshes on the GPU, error
// checks). Include only from .cpp files; it pulls in the GL headers.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <string>

#include "render/mesh.hpp"

namespace hyperdog::render::gl {

/// Compiles and links a vertex + fragment program; throws RenderError with the info log.
GLuint make_program(const char* name, const char* vertex_src, const char* fragment_src);

/// Throws RenderError naming `what` when glGetError reports an error.
void check(const char* what);

/// A triangle mesh in a VAO: interleaved position and normal (3 floats each), 32-bit indices.
struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei index_count = 0;
};
GpuMesh upload(const Mesh& mesh);
void destroy(GpuMesh& mesh);

}  // namespace hyperdog::render::gl
