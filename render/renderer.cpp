// One frame: the shadow pass, the main pass (robot, terrain, ground, sky), read-back with
// FXAA, then the HUD.
#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>

#include "render/edge_aa.hpp"
#include "render/hud.hpp"
#include "render/renderer_impl.hpp"

namespace hyperdog::render {

namespace {

// Projection range [m], ground extent around the camera target [m], checker cell [m].
constexpr double kNear_m = 0.02, kFar_m = 150.0;
constexpr double kGroundHalf_m = 70.0;
constexpr float kCell_m = 0.25f;
// Fog from start to end view depth [m] into the horizon colour; the sky's zenith colour.
constexpr float kFogStart_m = 6.0f, kFogEnd_m = 45.0f;
constexpr float kHorizon[3] = {0.80f, 0.85f, 0.90f};
constexpr float kZenith[3] = {0.32f, 0.50f, 0.78f};
// Shadow map: an orthographic box around the robot base [m], seen from the sun.
constexpr double kShadowHalf_m = 0.8, kShadowDistance_m = 3.0, kShadowDepth_m = 6.0;
// Depth bias of the shadow pass (slope factor, constant in depth units).
constexpr float kShadowBiasSlope = 2.0f, kShadowBiasUnits = 4.0f;

Eigen::Matrix3f normal_matrix(const Eigen::Isometry3d& t) {
  return t.linear().inverse().transpose().cast<float>();
}

}  // namespace

Eigen::Isometry3d Renderer::Impl::world_pose(const Drawable& d, const FrameState& frame) const {
  return d.kind == DrawKind::kRobot ? frame.link_poses[d.link] * d.local : d.local;
}

void Renderer::Impl::draw_mesh(const LitProgram& p, const Drawable& d, const Eigen::Isometry3d& pose) const {
  const Eigen::Matrix4f model_f = pose.matrix().cast<float>();
  const Eigen::Matrix3f normal_f = normal_matrix(pose);
  glUniformMatrix4fv(p.model, 1, GL_FALSE, model_f.data());
  glUniformMatrix3fv(p.normal, 1, GL_FALSE, normal_f.data());
  glUniform3fv(p.rgb, 1, d.rgb.data());
  glBindVertexArray(meshes[d.mesh].vao);
  glDrawElements(GL_TRIANGLES, meshes[d.mesh].index_count, GL_UNSIGNED_INT, nullptr);
}

void Renderer::Impl::draw_ground(const Drawable& d) const {
  // The plane (in its own frame) as a 3 x 3 grid of rectangles around the camera target: the
  // middle one covers the shadow map's footprint and alone samples it; all edges are shared.
  Eigen::Vector3d t = d.local.inverse() * camera.target_m;
  double xs[4] = {t.x() - kGroundHalf_m, t.x(), t.x(), t.x() + kGroundHalf_m};
  double ys[4] = {t.y() - kGroundHalf_m, t.y(), t.y(), t.y() + kGroundHalf_m};
  const Eigen::Vector3d sun_local = d.local.linear().transpose() * Renderer::sun_direction();
  const bool shadowed = options.shadows && std::abs(sun_local.z()) > 1e-3;
  if (shadowed) {
    // Footprint: the light box's corners (light eye space) carried along the sun onto z = 0.
    const Eigen::Matrix4d to_local = d.local.inverse().matrix() * light_view.inverse();
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (double cx : {-kShadowHalf_m, kShadowHalf_m}) {
      for (double cy : {-kShadowHalf_m, kShadowHalf_m}) {
        const Eigen::Vector3d p = (to_local * Eigen::Vector4d(cx, cy, -kShadowDistance_m, 1)).head<3>();
        const Eigen::Vector3d foot = p - sun_local * (p.z() / sun_local.z());
        for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], foot[k]), hi[k] = std::max(hi[k], foot[k]);
      }
    }
    xs[1] = std::clamp(lo[0], xs[0], xs[3]), xs[2] = std::clamp(hi[0], xs[0], xs[3]);
    ys[1] = std::clamp(lo[1], ys[0], ys[3]), ys[2] = std::clamp(hi[1], ys[0], ys[3]);
  }
  const Eigen::Vector3f normal = (d.local.linear() * Eigen::Vector3d::UnitZ()).cast<float>();
  for (int pass = 0; pass < 2; ++pass) {
    const LitProgram& p = pass == 0 ? ground : ground_shadowed;
    if (pass == 1 && !shadowed) break;
    glUseProgram(p.id);
    glUniform3fv(p.rgb, 1, d.rgb.data());
    glUniform3fv(p.plane_normal, 1, normal.data());
    glBindVertexArray(meshes[unit_quad].vao);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const bool middle = i == 1 && j == 1;
        if (middle != (pass == 1) || xs[i + 1] <= xs[i] || ys[j + 1] <= ys[j]) continue;
        Eigen::Affine3d rect = d.local * Eigen::Translation3d(0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]), 0) *
                               Eigen::Scaling(xs[i + 1] - xs[i], ys[j + 1] - ys[j], 1.0);
        const Eigen::Matrix4f model_f = rect.matrix().cast<float>();
        glUniformMatrix4fv(p.model, 1, GL_FALSE, model_f.data());
        glDrawElements(GL_TRIANGLES, meshes[unit_quad].index_count, GL_UNSIGNED_INT, nullptr);
      }
    }
  }
}

Eigen::Matrix4d Renderer::Impl::shadow_pass(const FrameState& frame) {
  // Light view: the sun's rotation, centred on the base, snapped to whole texels so the
  // shadow edges do not crawl as the robot moves.
  const Eigen::Vector3d sun = Renderer::sun_direction();
  const Eigen::Vector3d up = std::abs(sun.z()) > 0.99 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  light_view = look_at(sun, Eigen::Vector3d::Zero(), up);
  Eigen::Vector3d c = light_view.block<3, 3>(0, 0) * frame.base_pose.translation();
  const double texel_m = 2 * kShadowHalf_m / options.shadow_map_px;
  c.x() = std::round(c.x() / texel_m) * texel_m;
  c.y() = std::round(c.y() / texel_m) * texel_m;
  light_view.block<3, 1>(0, 3) = -c - Eigen::Vector3d(0, 0, kShadowDistance_m);
  const Eigen::Matrix4d light_vp = orthographic(kShadowHalf_m, kShadowHalf_m, kShadowDistance_m - kShadowDepth_m / 2,
                                                kShadowDistance_m + kShadowDepth_m / 2) *
                                   light_view;

  // Depth of every caster (robot and solid terrain; the ground plane casts on nothing).
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glViewport(0, 0, options.shadow_map_px, options.shadow_map_px);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(kShadowBiasSlope, kShadowBiasUnits);
  glUseProgram(depth);
  for (const Drawable& d : drawables) {
    if (d.kind == DrawKind::kGround) continue;
    const Eigen::Matrix4f mvp = (light_vp * world_pose(d, frame).matrix()).cast<float>();
    glUniformMatrix4fv(u_depth_mvp, 1, GL_FALSE, mvp.data());
    glBindVertexArray(meshes[d.mesh].vao);
    glDrawElements(GL_TRIANGLES, meshes[d.mesh].index_count, GL_UNSIGNED_INT, nullptr);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Clip [-1, 1] -> texture [0, 1].
  Eigen::Matrix4d bias = Eigen::Matrix4d::Identity() * 0.5;
  bias(3, 3) = 1.0;
  bias.block<3, 1>(0, 3).setConstant(0.5);
  return bias * light_vp;
}

void Renderer::Impl::main_pass(const FrameState& frame, const Eigen::Matrix4d& vp_gl,
                               const Eigen::Matrix4d& shadow_vp) {
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_samples > 0 ? msaa_fbo : resolve_fbo);
  glViewport(0, 0, options.width, options.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  // The projection flips y (rows come out top first), which flips the winding too.
  glFrontFace(GL_CW);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow_tex);

  // Per-frame uniforms of every lit variant.
  const Eigen::Matrix4f vp_f = vp_gl.cast<float>(), shadow_f = shadow_vp.cast<float>();
  const Eigen::Vector3f sun = Renderer::sun_direction().cast<float>(), eye = camera.eye_m.cast<float>();
  for (const LitProgram* p : {&robot, &solid, &solid_checker, &ground, &ground_shadowed}) {
    if (!p->id) continue;
    glUseProgram(p->id);
    glUniformMatrix4fv(p->view_proj, 1, GL_FALSE, vp_f.data());
    glUniformMatrix4fv(p->shadow_vp, 1, GL_FALSE, shadow_f.data());
    glUniform3fv(p->sun, 1, sun.data());
    glUniform3fv(p->eye, 1, eye.data());
    glUniform1f(p->cell, kCell_m);
    glUniform1i(p->shadow_map, 0);
    glUniform3fv(p->fog_rgb, 1, kHorizon);
    glUniform2f(p->fog_m, kFogStart_m, kFogEnd_m);
  }

  // Robot first (it hides the most), then solid terrain, then the ground.
  glUseProgram(robot.id);
  for (const Drawable& d : drawables) {
    if (d.kind == DrawKind::kRobot) draw_mesh(robot, d, world_pose(d, frame));
  }
  for (const Drawable& d : drawables) {
    if (d.kind != DrawKind::kSolid) continue;
    const LitProgram& p = d.checker ? solid_checker : solid;
    glUseProgram(p.id);
    draw_mesh(p, d, d.local);
  }
  for (const Drawable& d : drawables) {
    if (d.kind == DrawKind::kGround) draw_ground(d);
  }

  // Sky where nothing was drawn (depth still 1).
  glDisable(GL_CULL_FACE);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glUseProgram(sky);
  const Eigen::Matrix4f inv_f = vp_gl.inverse().cast<float>();
  glUniformMatrix4fv(u_sky_inv, 1, GL_FALSE, inv_f.data());
  glUniform3fv(u_sky_eye, 1, eye.data());
  glUniform3fv(u_sky_fog, 1, kHorizon);
  glUniform3fv(u_sky_zenith, 1, kZenith);
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
}

void Renderer::Impl::read_back() {
  // Resolve the samples, read RGB rows (already top first), then the optional FXAA.
  if (msaa_samples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    glBlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (fxaa) {
    glReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_UNSIGNED_BYTE, rgbl.data());
    gl::check("rendering a frame");
    edge_antialias_rgbl(rgbl.data(), options.width, options.height, image);
  } else {
    glReadPixels(0, 0, options.width, options.height, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
    gl::check("rendering a frame");
  }
}

const Image& Renderer::render(const FrameState& frame) {
  Impl& m = *impl_;
  if (frame.link_poses.size() != static_cast<size_t>(m.link_count)) {
    throw RenderError("frame has " + std::to_string(frame.link_poses.size()) + " link poses, model " + m.robot_name +
                      " has " + std::to_string(m.link_count) + " links");
  }
  m.make_current();

  // Camera of this frame; the fixed camera remembers the first frame's base position.
  const Eigen::Vector3d base_m = frame.base_pose.translation();
  if (!m.have_first) {
    m.first_base_m = base_m;
    m.have_first = true;
  }
  m.camera = camera_view(m.mode, base_m, m.first_base_m);
  const Eigen::Matrix4d view = look_at(m.camera.eye_m, m.camera.target_m, m.camera.up);
  const Eigen::Matrix4d proj =
      perspective(m.camera.fov_y_rad, static_cast<double>(m.options.width) / m.options.height, kNear_m, kFar_m);
  m.view_proj = proj * view;
  const Eigen::Matrix4d flip_y = Eigen::Vector4d(1, -1, 1, 1).asDiagonal();

  // Shadow pass, main pass, read back (+ FXAA), HUD.
  const Eigen::Matrix4d shadow_vp = m.options.shadows ? m.shadow_pass(frame) : Eigen::Matrix4d::Identity();
  m.main_pass(frame, flip_y * m.view_proj, shadow_vp);
  m.read_back();
  if (m.options.hud) draw_hud(m.image, frame.hud, m.options.hud_scale);
  return m.image;
}

const CameraView& Renderer::camera() const {
  return impl_->camera;
}
const Eigen::Matrix4d& Renderer::view_proj() const {
  return impl_->view_proj;
}
Projected Renderer::project(const Eigen::Vector3d& p_world_m) const {
  return render::project(impl_->view_proj, impl_->options.width, impl_->options.height, p_world_m);
}
Eigen::Vector3d Renderer::sun_direction() {
  return Eigen::Vector3d(0.30, -0.50, 0.81).normalized();
}
const RenderOptions& Renderer::options() const {
  return impl_->options;
}

}  // namespace hyperdog::render
