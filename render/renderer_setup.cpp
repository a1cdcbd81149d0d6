// Renderer set-up and tear-down: the OSMesa context, shader variants, framebuffers, and the
// scene (robot visuals, terrain) uploaded once.
#include "render/renderer.hpp"

#include <algorithm>
#include <string>

#include "render/primitives.hpp"
#include "render/renderer_impl.hpp"

namespace hyperdog::render {

LitProgram make_lit(const char* name, const shaders::LitFeatures& f) {
  LitProgram p;
  p.id = gl::make_program(name, shaders::lit_vertex(f).c_str(), shaders::lit_fragment(f).c_str());
  auto loc = [&](const char* u) { return glGetUniformLocation(p.id, u); };
  p.model = loc("u_model");
  p.normal = loc("u_normal");
  p.view_proj = loc("u_view_proj");
  p.shadow_vp = loc("u_shadow_vp");
  p.rgb = loc("u_rgb");
  p.plane_normal = loc("u_plane_normal");
  p.cell = loc("u_cell_m");
  p.sun = loc("u_sun");
  p.eye = loc("u_eye");
  p.shadow_map = loc("u_shadow_map");
  p.fog_rgb = loc("u_fog_rgb");
  p.fog_m = loc("u_fog_m");
  return p;
}

void Renderer::Impl::make_current() {
  if (OSMesaGetCurrentContext() == context) return;
  if (!OSMesaMakeCurrent(context, osmesa_buffer.data(), GL_UNSIGNED_BYTE, options.width, options.height)) {
    throw RenderError("OSMesaMakeCurrent failed for a " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) + " image");
  }
}

void Renderer::Impl::create_context() {
  // Core profile 3.3, RGBA, 24-bit depth; everything is drawn into our own framebuffers.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context) throw RenderError("OSMesaCreateContextAttribs failed (OpenGL 3.3 core profile through libOSMesa)");
  osmesa_buffer.assign(static_cast<size_t>(options.width) * options.height * 4, 0);
  make_current();
}

void Renderer::Impl::create_programs() {
  // Lit variants; llvmpipe pays for every compiled-in feature on every pixel.
  const bool sh = options.shadows;
  robot = make_lit("robot", {.shadow = sh, .specular = true});
  solid = make_lit("terrain", {.shadow = sh});
  solid_checker = make_lit("checkered terrain", {.shadow = sh, .checker = true});
  ground = make_lit("ground", {.checker = true, .flat = true});
  if (sh) ground_shadowed = make_lit("shadowed ground", {.shadow = true, .checker = true, .flat = true});
  // Shadow depth and sky.
  depth = gl::make_program("depth", shaders::kDepthVertex, shaders::kDepthFragment);
  sky = gl::make_program("sky", shaders::kSkyVertex, shaders::kSkyFragment);
  u_depth_mvp = glGetUniformLocation(depth, "u_mvp");
  u_sky_inv = glGetUniformLocation(sky, "u_inv_view_proj");
  u_sky_eye = glGetUniformLocation(sky, "u_eye");
  u_sky_fog = glGetUniformLocation(sky, "u_fog_rgb");
  u_sky_zenith = glGetUniformLocation(sky, "u_zenith_rgb");
  glGenVertexArrays(1, &empty_vao);
  gl::check("creating the shader programs");
}

void Renderer::Impl::create_framebuffers() {
  const int w = options.width, h = options.height;
  // Single-sampled target (read back); with MSAA, a multisampled target resolved into it.
  auto make_target = [&](GLuint& fbo, GLuint& color, GLuint& depth_rb, int n_samples) {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, n_samples, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glGenRenderbuffers(1, &depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, n_samples, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("render target " + std::to_string(w) + "x" + std::to_string(h) + " with " +
                        std::to_string(n_samples) + " samples is not supported");
    }
  };
  make_target(resolve_fbo, resolve_color, resolve_depth, 0);
  if (msaa_samples > 0) make_target(msaa_fbo, msaa_color, msaa_depth, msaa_samples);

  // Shadow map: a depth texture compared in the shader (bilinear: 2x2 PCF), lit outside its border.
  if (options.shadows) {
    const int s = options.shadow_map_px;
    glGenTextures(1, &shadow_tex);
    glBindTexture(GL_TEXTURE_2D, shadow_tex);
    // 16-bit depth: half the clear and fetch cost of 24-bit in llvmpipe, ample for the 6 m deep shadow box.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, s, s, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1, 1, 1, 1};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &shadow_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_tex, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("shadow map of " + std::to_string(s) + " px is not supported");
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::check("creating the framebuffers");
}

int Renderer::Impl::add_mesh(const Mesh& mesh) {
  meshes.push_back(gl::upload(mesh));
  return static_cast<int>(meshes.size()) - 1;
}

void Renderer::Impl::add_robot(const RobotScene& robot) {
  // Every visual in order; a shared mesh is checked and uploaded when first used.
  std::vector<int> gpu_mesh(robot.meshes.size(), -1);
  for (size_t i = 0; i < robot.visuals.size(); ++i) {
    const RobotVisual& v = robot.visuals[i];
    const std::string where = "robot visual " + std::to_string(i);
    if (v.link < 0 || v.link >= robot.link_count) {
      throw RenderError(where + ": link " + std::to_string(v.link) + " is not one of the " +
                        std::to_string(robot.link_count) + " links");
    }
    Drawable d;
    d.kind = DrawKind::kRobot;
    d.link = v.link;
    d.local = v.origin;
    d.rgb = v.rgba.head<3>().cast<float>();
    switch (v.kind) {
      case ShapeKind::kBox:
        d.mesh = add_mesh(box_mesh(v.box_size_m));
        break;
      case ShapeKind::kCylinder:
        d.mesh = add_mesh(cylinder_mesh(v.radius_m, v.length_m));
        break;
      case ShapeKind::kSphere:
        d.mesh = add_mesh(sphere_mesh(v.radius_m));
        break;
      case ShapeKind::kMesh: {
        if (v.mesh < 0 || static_cast<size_t>(v.mesh) >= robot.meshes.size()) {
          throw RenderError(where + ": mesh " + std::to_string(v.mesh) + " is not one of the " +
                            std::to_string(robot.meshes.size()) + " meshes");
        }
        int& g = gpu_mesh[v.mesh];
        if (g < 0) {
          const Mesh& mesh = robot.meshes[v.mesh];
          const bool ok = mesh.normals.size() == mesh.vertices.size() && mesh.indices.size() % 3 == 0 &&
                          std::all_of(mesh.indices.begin(), mesh.indices.end(),
                                      [&](unsigned k) { return k < mesh.vertices.size(); });
          if (!ok) {
            throw RenderError(where + ": mesh " + std::to_string(v.mesh) +
                              " needs one normal per vertex and three vertex indices per triangle");
          }
          g = add_mesh(mesh);
        }
        d.mesh = g;
        break;
      }
    }
    drawables.push_back(d);
  }
}

void Renderer::Impl::add_terrain(const std::vector<TerrainItem>& terrain) {
  unit_quad = add_mesh(plane_mesh(0.5));
  for (size_t i = 0; i < terrain.size(); ++i) {
    const TerrainItem& t = terrain[i];
    Drawable d;
    d.local = t.pose;
    d.rgb = t.rgb.cast<float>();
    d.checker = t.checker;
    const std::string where = "terrain item " + std::to_string(i);
    switch (t.kind) {
      case TerrainKind::kPlane:
        d.kind = DrawKind::kGround;
        break;
      case TerrainKind::kBox:
        if ((t.size_m.array() <= 0.0).any()) throw RenderError(where + ": box size must be positive");
        d.mesh = add_mesh(box_mesh(t.size_m));
        break;
      case TerrainKind::kHeightfield:
        if (t.rows < 2 || t.cols < 2 || t.cell_m <= 0.0 ||
            t.heights_m.size() != static_cast<size_t>(t.rows) * static_cast<size_t>(t.cols)) {
          throw RenderError(where + ": heightfield needs rows, cols >= 2, cell_m > 0 and rows * cols heights");
        }
        d.mesh = add_mesh(heightfield_mesh(t.rows, t.cols, t.cell_m, t.heights_m));
        break;
    }
    drawables.push_back(d);
  }
}

Renderer::Renderer(const SceneStatic& scene, const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  validate(options);
  if (scene.robot.link_count < 1) throw RenderError("render scene has no model (no robot links)");
  Impl& m = *impl_;
  m.options = options;
  m.mode = parse_camera_mode(options.camera);
  m.robot_name = scene.robot.name;
  m.link_count = scene.robot.link_count;
  const bool aa = options.samples > 1;
  m.msaa_samples = aa && options.antialias == "msaa" ? options.samples : 0;
  m.fxaa = aa && options.antialias == "fxaa";
  m.image.width = options.width;
  m.image.height = options.height;
  m.image.rgb.assign(static_cast<size_t>(options.width) * options.height * 3, 0);
  if (m.fxaa) m.rgbl.assign(static_cast<size_t>(options.width) * options.height * 4, 0);
  m.create_context();
  m.create_programs();
  m.create_framebuffers();
  m.add_terrain(scene.terrain);
  m.add_robot(scene.robot);
  gl::check("uploading the scene");
}

Renderer::~Renderer() {
  Impl& m = *impl_;
  if (!m.context) return;
  // GL objects go with the context; make it current so nothing leaks into another one.
  if (OSMesaGetCurrentContext() == m.context ||
      OSMesaMakeCurrent(m.context, m.osmesa_buffer.data(), GL_UNSIGNED_BYTE, m.options.width, m.options.height)) {
    for (gl::GpuMesh& g : m.meshes) gl::destroy(g);
    const GLuint fbos[] = {m.msaa_fbo, m.resolve_fbo, m.shadow_fbo};
    const GLuint rbs[] = {m.msaa_color, m.msaa_depth, m.resolve_color, m.resolve_depth};
    glDeleteFramebuffers(3, fbos);
    glDeleteRenderbuffers(4, rbs);
    glDeleteTextures(1, &m.shadow_tex);
    glDeleteVertexArrays(1, &m.empty_vao);
    for (GLuint p : {m.robot.id, m.solid.id, m.solid_checker.id, m.ground.id, m.ground_shadowed.id, m.depth, m.sky}) {
      glDeleteProgram(p);
    }
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(m.context);
}

}  // namespace hyperdog::render
