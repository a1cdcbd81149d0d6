#include "render/gl_util.hpp"

#include <vector>

#include "render/options.hpp"

namespace hyperdog::render::gl {

namespace {

GLuint compile(const char* name, GLenum type, const char* src) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &src, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw RenderError(std::string("compiling the ") + name + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                      " shader: " + log);
  }
  return shader;
}

}  // namespace

GLuint make_program(const char* name, const char* vertex_src, const char* fragment_src) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_src);
  const GLuint fs = compile(name, GL_FRAGMENT_SHADER, fragment_src);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw RenderError(std::string("linking the ") + name + " shader program: " + log);
  }
  return program;
}

void check(const char* what) {
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw RenderError(std::string("OpenGL error 0x") + std::to_string(err) + " in " + what);
}

GpuMesh upload(const Mesh& mesh) {
  // Interleave positions and normals.
  std::vector<float> data;
  data.reserve(mesh.vertices.size() * 6);
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    data.insert(data.end(), mesh.vertices[i].data(), mesh.vertices[i].data() + 3);
    data.insert(data.end(), mesh.normals[i].data(), mesh.normals[i].data() + 3);
  }
  // Buffers and the vertex layout: location 0 position, 1 normal.
  GpuMesh g;
  g.index_count = static_cast<GLsizei>(mesh.indices.size());
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(unsigned)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  return g;
}

void destroy(GpuMesh& g) {
  glDeleteBuffers(1, &g.ibo);
  glDeleteBuffers(1, &g.vbo);
  glDeleteVertexArrays(1, &g.vao);
  g = GpuMesh{};
}

}  // namespace hyperdog::render::gl
