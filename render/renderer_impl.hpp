#pragma once
// Internal to render/: the Renderer's state, shared by renderer_setup.cpp (context, programs,
// buffers, scene upload) and renderer.cpp (the passes of one frame).

// gl_util.hpp first: it declares the GL 3.3 core prototypes before osmesa.h pulls in gl.h.
#include "render/gl_util.hpp"

#include <GL/osmesa.h>

#include <string>
#include <vector>

#include "render/renderer.hpp"
#include "render/shaders.hpp"

namespace hyperdog::render {

// A lit-program variant and its uniform locations (-1: compiled out).
struct LitProgram {
  GLuint id = 0;
  GLint model = -1, normal = -1, view_proj = -1, shadow_vp = -1, rgb = -1, plane_normal = -1, cell = -1, sun = -1,
        eye = -1, shadow_map = -1, fog_rgb = -1, fog_m = -1;
};

/// Compiles a lit variant and looks up its uniforms.
LitProgram make_lit(const char* name, const shaders::LitFeatures& f);

// One drawable: a GPU mesh placed relative to a link (robot) or the world (terrain).
enum class DrawKind { kRobot, kSolid, kGround };
struct Drawable {
  DrawKind kind = DrawKind::kSolid;
  int mesh = 0;                                             // index into Impl::meshes (unused for the ground)
  int link = -1;                                            // robot link (FrameState::link_poses)
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // in the link frame / world
  Eigen::Vector3f rgb = Eigen::Vector3f::Ones();
  bool checker = false;
};

struct Renderer::Impl {
  RenderOptions options;
  CameraMode mode = CameraMode::kFollow;
  std::string robot_name;  // named in frame errors
  int link_count = 0;      // link poses a frame must carry
  int msaa_samples = 0;    // 0: single-sampled rendering
  bool fxaa = false;

  // Context and its (unused) default framebuffer.
  OSMesaContext context = nullptr;
  std::vector<uint8_t> osmesa_buffer;

  // Programs: robot, terrain solids (plain and checkered), ground with and without shadow.
  LitProgram robot, solid, solid_checker, ground, ground_shadowed;
  GLuint depth = 0, sky = 0, empty_vao = 0;
  GLint u_depth_mvp = -1, u_sky_inv = -1, u_sky_eye = -1, u_sky_fog = -1, u_sky_zenith = -1;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0, resolve_depth = 0;
  GLuint shadow_fbo = 0, shadow_tex = 0;

  // Scene: meshes (the last one a unit ground quad) and what to draw with them.
  std::vector<gl::GpuMesh> meshes;
  int unit_quad = -1;
  std::vector<Drawable> drawables;

  // Per-frame state and results.
  bool have_first = false;
  Eigen::Vector3d first_base_m = Eigen::Vector3d::Zero();
  CameraView camera;
  Eigen::Matrix4d view_proj = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d light_view = Eigen::Matrix4d::Identity();  // world -> light eye, this frame
  Image image;
  std::vector<uint8_t> rgbl;  // FXAA input: RGB + luma (alpha), rows top first

  void make_current();
  void create_context();
  void create_programs();
  void create_framebuffers();
  int add_mesh(const Mesh& mesh);
  void add_robot(const RobotScene& robot);
  void add_terrain(const std::vector<TerrainItem>& terrain);
  Eigen::Isometry3d world_pose(const Drawable& d, const FrameState& frame) const;
  void draw_mesh(const LitProgram& p, const Drawable& d, const Eigen::Isometry3d& pose) const;
  void draw_ground(const Drawable& d) const;
  Eigen::Matrix4d shadow_pass(const FrameState& frame);
  void main_pass(const FrameState& frame, const Eigen::Matrix4d& vp_gl, const Eigen::Matrix4d& shadow_vp);
  void read_back();
};

}  // namespace hyperdog::render
