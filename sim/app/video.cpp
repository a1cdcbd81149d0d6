// Video and PNG frames of a run.

#include "sim/app/video.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "render/backend.hpp"
#include "render/frame_sampler.hpp"
#include "sim/app/robot_scene.hpp"
#include "sim/app/terrain_scene.hpp"
#include "sim/expect/kind.hpp"
#include "sim/run/protection_events.hpp"
#include "sim/sensors/imu.hpp"

namespace hyperdog::sim {
namespace {

const char* gait_name(controller::GaitType g) {
  switch (g) {
    case controller::GaitType::kGiveHand:
      return "give hand";
    case controller::GaitType::kTrot:
      return "trot";
    case controller::GaitType::kWalk:
      return "walk";
    case controller::GaitType::kShortTrot:
      return "short trot";
  }
  return "?";
}

// Each expectation's live state: failed for good, pending before its window or while its
// verdict would be a failure that can still turn (a distance still short), else passing.
void hud_expectations(const ExpectationTracker& tracker, std::vector<render::HudExpectation>& out) {
  out.clear();
  for (const LiveExpectation& l : tracker.live()) {
    render::HudExpectation& h = out.emplace_back();
    h.name = l.result.name;
    h.value = l.result.value;
    h.unit = l.result.unit;
    h.verdict = l.failed                       ? render::HudVerdict::kFailed
                : l.started && l.result.passed ? render::HudVerdict::kPassing
                                               : render::HudVerdict::kPending;
    if (!l.started) h.value = std::numeric_limits<double>::quiet_NaN();  // nothing measured yet
  }
}

}  // namespace

struct RunRecorder::Impl {
  std::string scenario_name;
  double duration_s = 0.0;
  render::FrameSampler sampler;
  // From the renderer module, loaded here (the first video of the process).
  std::unique_ptr<render::FrameRenderer> renderer;
  std::unique_ptr<render::ImageSink> video;
  std::unique_ptr<render::ImageSink> pngs;
  int64_t frame_limit = 0;
  int64_t frames = 0;
  bool has_expectations = false;
  bool failed = false;
  render::FrameState state;

  // On the last frame (1/fps before the end) the verdict as it stands then.
  static bool passes_at_end(const ExpectationTracker& e) {
    for (const ExpectationResult& r : e.results())
      if (!r.passed) return false;
    return true;
  }

  Impl(const VideoArgs& a, const Scenario& s, const ModelSpec& m)
      : scenario_name(s.name), duration_s(s.duration_s), sampler(s.timestep_s, a.render.fps) {
    // Options, then the scene (mesh files loaded here): every error before any simulation.
    render::validate(a.render);
    const render::SceneStatic scene{robot_scene(m), terrain_items(s.terrain)};
    const render::Backend& backend = render::backend();
    renderer = backend.renderer(scene, a.render);
    if (!a.video_path.empty())
      video = backend.video_writer(a.video_path, a.render.width, a.render.height, a.render.fps);
    if (!a.frames_dir.empty()) pngs = backend.png_sequence(a.frames_dir);
    frame_limit = sampler.frame_count(duration_s);
    has_expectations = !s.expectations.empty();
  }
};

RunRecorder::RunRecorder(const VideoArgs& args, const Scenario& scenario, const ModelSpec& model)
    : impl_(std::make_unique<Impl>(args, scenario, model)) {}
RunRecorder::~RunRecorder() = default;

void RunRecorder::operator()(const ScenarioSim& sim, int64_t steps_done, const ExpectationTracker& expectations) {
  Impl& r = *impl_;
  const int64_t k = r.sampler.frame_at_step(steps_done);
  if (k < 0 || k >= r.frame_limit) return;
  // The world's state at the frame's step: link poses and the HUD's numbers.
  const Robot& robot = sim.robot();
  render::FrameState& f = r.state;
  f.t_s = sim.world().time_s();
  f.link_poses.resize(robot.model().links.size());
  for (size_t l = 0; l < f.link_poses.size(); ++l) f.link_poses[l] = robot.link_pose(static_cast<int>(l));
  f.base_pose = robot.base_pose();
  render::Hud& h = f.hud;
  h.scenario = r.scenario_name;
  h.t_s = f.t_s;
  const Eigen::Vector3d v = f.base_pose.linear().transpose() * robot.base_linear_velocity();
  h.vx = v.x();
  h.vy = v.y();
  h.wz = robot.base_angular_velocity().z();
  // Attitude (true, not the IMU's) and the base's height over the terrain under it.
  const Eigen::Vector3d rpy = roll_pitch_yaw_from(Eigen::Quaterniond(f.base_pose.linear()));
  h.roll_deg = rpy.x() * kRadToDeg;
  h.pitch_deg = rpy.y() * kRadToDeg;
  const Eigen::Vector3d p = f.base_pose.translation();
  const double ground_m = sim.world().terrain_height(p.x(), p.y());
  h.height_m = p.z() - (std::isfinite(ground_m) ? ground_m : 0.0);
  hud_expectations(expectations, h.expectations);
  // FAIL from the frame on which an expectation has failed for good; PASS on the last frame
  // when every expectation holds (a scenario without expectations stays "running").
  if (r.has_expectations && !r.failed) r.failed = expectations.failed_so_far();
  const bool last = k == r.frame_limit - 1;
  h.status = r.failed ? "FAIL" : (last && r.has_expectations && r.passes_at_end(expectations)) ? "PASS" : "running";
  if (const controller::ControllerOutput* o = sim.controller_output()) {
    h.cmd_vx = o->vx_mps;
    h.cmd_vy = o->vy_mps;
    h.cmd_wz = o->yaw_rate_radps;
    h.gait = static_cast<int>(o->gait_type);
    const bool failsafe = o->failsafe != controller::FailsafeState::kNormal;
    h.gait_name = o->walking ? gait_name(o->gait_type) : failsafe ? "stopped" : "standing";
    h.failsafe = safety_state_text(*o);
  }
  if (const HyperdogTwin* twin = sim.twin())
    for (int l = 0; l < kNumLegs; ++l) h.contact[l] = twin->readout().contact_force_N[l] > 1.0;
  const render::Image& img = r.renderer->render(f);
  if (r.video) r.video->write(img);
  if (r.pngs) r.pngs->write(img);
  ++r.frames;
}

void RunRecorder::finish() {
  if (impl_->video) impl_->video->close();
}

int64_t RunRecorder::frames() const {
  return impl_->frames;
}

}  // namespace hyperdog::sim
