// Expectations over a run: per step, shared base quantities once, then one pass over the
// expectations' preallocated trackers; the verdicts and their reasons at the end.

#include "sim/run/expectations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "sim/run/scenario_sim.hpp"
#include "sim/sensors/imu.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPawLoaded_N = 1.0;  // `standing`: a contact link carries weight (as StanceSlip)

// Quantities every expectation shares, computed once per step (some only when needed).
struct Frame {
  int64_t step = 0;
  double t_s = 0.0;
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();      // base origin, world
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();    // base origin velocity, world
  double wz_radps = 0.0;                              // world z angular rate
  double speed_mps = 0.0;                             // horizontal speed
  double tilt_deg = 0.0;                              // body z from world z
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  // needs.rpy
  double yaw_unwrapped_rad = 0.0;                     // needs.yaw
  double height_m = 0.0;                              // needs.height: above the terrain under the base
  bool base_contact = false;                          // needs.contact: the base touched anything
  bool stopped = false;                               // needs.stopped: the `stopped` condition, unheld
  bool paws_loaded = false;                           // needs.paws: every contact link loaded
};

struct Needs {
  bool rpy = false, yaw = false, height = false, contact = false, stopped = false, paws = false;
};

// The largest value offered, with when and where (a channel, paw or joint index).
struct Peak {
  double value = -kInf;
  double t_s = kNaN;
  int which = -1;
  void offer(double v, double t, int w) {
    if (v > value) {
      value = v;
      t_s = t;
      which = w;
    }
  }
};

// One expectation's running state; sized at construction.
struct Track {
  Expectation e;
  int64_t from_step = 0, to_step = 0;
  Peak hi, lo;                                                                 // lo holds the negated minimum
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();  // distance
  double yaw0 = 0.0, yaw1 = 0.0;                                               // heading change [rad]
  double sum = 0.0, last = kNaN;                                               // signal mean and final
  int64_t samples = 0;
  std::vector<double> slip_m;  // max_stance_slip: per contact link, this stance phase so far
  double fall_t_s = kNaN;      // no_fall: first fall
  bool fall_by_contact = false;
  double fall_tilt_deg = 0.0;
  int64_t deadline_step = 0, hold_steps = 0, onset_step = -1, event_step = -1;  // event
  int link = -1;               // signal link_z_m: ModelSpec link index
  bool done = false;
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// A time with up to three decimals, trailing zeros dropped.
std::string fmt_t(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::string with_unit(double v, const std::string& unit) {
  return unit.empty() ? fmt(v) : fmt(v) + " " + unit;
}

bool within(const Expectation& e, double v) {
  return (!e.has_min || v >= e.min) && (!e.has_max || v <= e.max);
}

// "within [a, b] m", "<= b m", "< min a m", ...
std::string verdict(const Expectation& e, double v, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  if (std::isnan(v)) return "not measured";
  if (e.has_min && v < e.min) return "< min " + fmt(e.min) + u;
  if (e.has_max && v > e.max) return "> max " + fmt(e.max) + u;
  if (e.has_min && e.has_max) return "within [" + fmt(e.min) + ", " + fmt(e.max) + "]" + u;
  return e.has_min ? ">= " + fmt(e.min) + u : "<= " + fmt(e.max) + u;
}

double wrap(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

}  // namespace

struct ExpectationTracker::Impl {
  std::vector<Track> tracks;
  Needs needs;
  double dt_s = 0.001;
  double duration_s = 0.0;
  std::string trigger_text[4];  // per ExpectTrigger, for reasons
  std::vector<int> feet;        // contact links (StanceSlip's order)
  std::vector<std::string> foot_names;
  std::vector<std::string> channel_names;  // "servo 4 (FL_upper_joint)" or "joint FL_upper_joint"
  std::vector<std::string> paw_names;
  // PD models: the revolute joints the PD drives (tracking error against ScenarioSim::hold()).
  std::vector<int> pd_joints;
  double last_yaw_rad = 0.0;
  double yaw_unwrapped_rad = 0.0;
  int64_t last_step = 0;  // the last step observed

  void observe(const ScenarioSim& sim, const StanceSlip* slip);
  void frame(const ScenarioSim& sim, Frame& f);
  bool event_now(const Track& tr, const Frame& f, const controller::ControllerOutput* c) const;
  double signal_now(ExpectSignal s, const Frame& f, const TwinReadout* r, const controller::ControllerOutput* c) const;
  ExpectationResult result(const Track& tr) const;
};

ExpectationTracker::ExpectationTracker(const Scenario& s, const ScenarioSim& sim) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.dt_s = s.timestep_s;
  m.duration_s = s.duration_s;
  const ModelSpec& model = sim.model();
  const HyperdogTwin* twin = sim.twin();
  m.feet = contact_links(model);
  for (int l : m.feet) m.foot_names.push_back(model.links[l].name);
  if (twin) {
    for (int c = 0; c < kNumServos; ++c)
      m.channel_names.push_back("servo " + std::to_string(c) + " (" + model.joints[twin->params().servo_joint[c]].name +
                                ")");
    for (int l = 0; l < kNumLegs; ++l) m.paw_names.push_back(model.links[twin->params().paw_link[l]].name);
  } else {
    for (size_t j = 0; j < model.joints.size(); ++j)
      if (model.joints[j].type == JointType::kRevolute || model.joints[j].type == JointType::kContinuous) {
        m.pd_joints.push_back(static_cast<int>(j));
        m.channel_names.push_back("joint " + model.joints[j].name);
      }
  }

  // One tracker per expectation; what the per-step frame must compute.
  for (const Expectation& e : s.expectations) {
    const auto unmeasurable = [&](const std::string& why) {
      throw ScenarioError(s.path + ":" + std::to_string(e.line) + ": expectation '" + e.name + "' (" +
                          to_string(e.kind) + ") " + why);
    };
    constexpr const char* kNoTwin =
        "needs the twin's actuator models (the model has no <twin> element, or model.actuator_models is false)";
    Track tr;
    tr.e = e;
    tr.from_step = std::llround(e.from_s / m.dt_s);
    tr.to_step = std::llround(e.to_s / m.dt_s);
    switch (e.kind) {
      case ExpectKind::kNoFall:
        m.needs.contact = true;
        break;
      case ExpectKind::kHeadingChange:
        m.needs.yaw = true;
        break;
      case ExpectKind::kHeight:
        m.needs.height = true;
        break;
      case ExpectKind::kMaxStanceSlip:
        tr.slip_m.assign(m.feet.size(), 0.0);
        break;
      case ExpectKind::kMaxPawCompression:
      case ExpectKind::kMaxServoCurrent:
        if (!twin) unmeasurable(kNoTwin);
        break;
      case ExpectKind::kEvent:
        if (event_needs_controller(e.event) && !sim.controller_output())
          unmeasurable(std::string("event '") + to_string(e.event) + "' needs the controller drive");
        tr.from_step = std::llround(e.trigger_s / m.dt_s);
        tr.deadline_step = std::min<int64_t>(std::llround((e.trigger_s + e.within_s) / m.dt_s), tr.to_step);
        if (e.event == ExpectEvent::kStopped || e.event == ExpectEvent::kStanding) {
          tr.hold_steps = std::llround(kStoppedHold_s / m.dt_s);
          m.needs.stopped = true;
        }
        if (e.event == ExpectEvent::kStanding) m.needs.paws = true;
        if (e.event == ExpectEvent::kFallen || e.event == ExpectEvent::kStanding) m.needs.contact = true;
        break;
      case ExpectKind::kSignal:
        if (signal_needs_twin(e.signal) && !twin) unmeasurable(kNoTwin);
        if (signal_needs_controller(e.signal) && !sim.controller_output())
          unmeasurable("needs the controller drive (a gamepad section)");
        if (e.signal == ExpectSignal::kHeight) m.needs.height = true;
        if (e.signal == ExpectSignal::kLinkZ) {
          const auto& links = sim.model().links;
          for (size_t l = 0; l < links.size(); ++l)
            if (links[l].name == e.link) tr.link = static_cast<int>(l);
          if (tr.link < 0) unmeasurable("link '" + e.link + "' is not a link of model '" + sim.model().name + "'");
        }
        if (e.signal == ExpectSignal::kRoll || e.signal == ExpectSignal::kPitch || e.signal == ExpectSignal::kYaw)
          m.needs.rpy = true;
        break;
      default:
        break;
    }
    m.tracks.push_back(std::move(tr));
  }
  m.trigger_text[static_cast<int>(ExpectTrigger::kStart)] = "the start";
  m.trigger_text[static_cast<int>(ExpectTrigger::kLinkLoss)] = "link loss";
  m.trigger_text[static_cast<int>(ExpectTrigger::kPush)] = "the push";
  m.trigger_text[static_cast<int>(ExpectTrigger::kTime)] = "t";
  const Eigen::Matrix3d r = sim.robot().base_pose().linear();
  m.last_yaw_rad = std::atan2(r(1, 0), r(0, 0));
  m.observe(sim, nullptr);
}

ExpectationTracker::~ExpectationTracker() = default;

void ExpectationTracker::update(const ScenarioSim& sim, const StanceSlip& slip) {
  impl_->observe(sim, &slip);
}

void ExpectationTracker::Impl::frame(const ScenarioSim& sim, Frame& f) {
  const Robot& robot = sim.robot();
  const Eigen::Isometry3d pose = robot.base_pose();
  const Eigen::Matrix3d& r = pose.linear();
  f.step = sim.world().steps();
  f.t_s = static_cast<double>(f.step) * dt_s;
  f.p_m = pose.translation();
  f.v_mps = robot.base_linear_velocity();
  f.wz_radps = robot.base_angular_velocity().z();
  f.speed_mps = f.v_mps.head<2>().norm();
  f.tilt_deg = std::acos(std::clamp(r(2, 2), -1.0, 1.0)) * kRadToDeg;
  if (needs.rpy) f.rpy_rad = roll_pitch_yaw_from(Eigen::Quaterniond(r));
  if (needs.yaw) {
    const double yaw = std::atan2(r(1, 0), r(0, 0));
    yaw_unwrapped_rad += wrap(yaw - last_yaw_rad);
    last_yaw_rad = yaw;
    f.yaw_unwrapped_rad = yaw_unwrapped_rad;
  }
  if (needs.height) {
    // Where there is no terrain under the base the height is over z = 0.
    const double ground = sim.world().terrain_height(f.p_m.x(), f.p_m.y());
    f.height_m = f.p_m.z() - (std::isfinite(ground) ? ground : 0.0);
  }
  if (needs.contact) f.base_contact = robot.in_contact(0);
  if (needs.stopped) {
    bool swinging = false;
    if (const controller::ControllerOutput* c = sim.controller_output())
      swinging = std::any_of(c->in_swing.begin(), c->in_swing.end(), [](bool b) { return b; });
    f.stopped = f.speed_mps < kStoppedSpeed_mps && std::abs(f.wz_radps) < kStoppedYawRate_radps && !swinging;
  }
  if (needs.paws) {
    f.paws_loaded = true;
    for (int l : feet) f.paws_loaded = f.paws_loaded && robot.contact_force(l).z() > kPawLoaded_N;
  }
}

bool ExpectationTracker::Impl::event_now(const Track& tr, const Frame& f, const controller::ControllerOutput* c) const {
  using controller::FailsafeState;
  switch (tr.e.event) {
    case ExpectEvent::kFailsafe:
      return c->failsafe != FailsafeState::kNormal;
    case ExpectEvent::kLinkHold:
      return c->failsafe == FailsafeState::kLinkHold || c->failsafe == FailsafeState::kLinkLost;
    case ExpectEvent::kLinkLost:
      return c->failsafe == FailsafeState::kLinkLost;
    case ExpectEvent::kFallDetected:
      return c->fall_detected || c->failsafe == FailsafeState::kFallen;
    case ExpectEvent::kServosOff:
      return !c->servos_enabled;
    case ExpectEvent::kActive:
      return c->active;
    case ExpectEvent::kWalking:
      return c->walking;
    case ExpectEvent::kNotWalking:
      return !c->walking;
    case ExpectEvent::kFallen:
      return f.base_contact || f.tilt_deg > kFallTilt_deg;
    case ExpectEvent::kStopped:
      return f.stopped;
    case ExpectEvent::kStanding:
      return f.stopped && f.paws_loaded && !f.base_contact && f.tilt_deg < kStandingTilt_deg;
  }
  return false;
}

double ExpectationTracker::Impl::signal_now(ExpectSignal s, const Frame& f, const TwinReadout* r,
                                            const controller::ControllerOutput* c) const {
  switch (s) {
    case ExpectSignal::kX:
      return f.p_m.x();
    case ExpectSignal::kY:
      return f.p_m.y();
    case ExpectSignal::kZ:
      return f.p_m.z();
    case ExpectSignal::kHeight:
      return f.height_m;
    case ExpectSignal::kRoll:
      return f.rpy_rad.x() * kRadToDeg;
    case ExpectSignal::kPitch:
      return f.rpy_rad.y() * kRadToDeg;
    case ExpectSignal::kYaw:
      return f.rpy_rad.z() * kRadToDeg;
    case ExpectSignal::kTilt:
      return f.tilt_deg;
    case ExpectSignal::kVx:
      return f.v_mps.x();
    case ExpectSignal::kVy:
      return f.v_mps.y();
    case ExpectSignal::kVz:
      return f.v_mps.z();
    case ExpectSignal::kSpeed:
      return f.speed_mps;
    case ExpectSignal::kYawRate:
      return f.wz_radps * kRadToDeg;
    case ExpectSignal::kLinkZ:  // per link: read in observe()
      return kNaN;
    case ExpectSignal::kBatteryV:
      return r->battery_V;
    case ExpectSignal::kBatterySoc:
      return r->battery_soc;
    case ExpectSignal::kBatteryCurrent:
      return r->battery_current_A;
    case ExpectSignal::kEnergy:
      return r->energy_J;
    case ExpectSignal::kCmdVx:
      return c->vx_mps;
    case ExpectSignal::kCmdVy:
      return c->vy_mps;
    case ExpectSignal::kCmdYawRate:
      return c->yaw_rate_radps * kRadToDeg;
  }
  return kNaN;
}

void ExpectationTracker::Impl::observe(const ScenarioSim& sim, const StanceSlip* slip) {
  Frame f;
  frame(sim, f);
  const int64_t k = f.step;
  last_step = k;
  const double t = f.t_s;
  const TwinReadout* r = sim.twin() ? &sim.twin()->readout() : nullptr;
  const controller::ControllerOutput* c = sim.controller_output();
  const Robot& robot = sim.robot();
  for (Track& tr : tracks) {
    const Expectation& e = tr.e;
    // Events run from their trigger until they have happened (also past the deadline, to
    // report how late); everything else within its window.
    // Before the first step neither the controller nor the actuators have run: their
    // outputs and readouts are not yet a state.
    if (!slip &&
        ((e.kind == ExpectKind::kEvent && event_needs_controller(e.event)) ||
         (e.kind == ExpectKind::kSignal && (signal_needs_controller(e.signal) || signal_needs_twin(e.signal))) ||
         (r && e.kind == ExpectKind::kMaxTrackingError) || e.kind == ExpectKind::kMaxPawCompression ||
         e.kind == ExpectKind::kMaxServoCurrent))
      continue;
    if (e.kind == ExpectKind::kEvent) {
      if (tr.done || k < tr.from_step) continue;
      if (event_now(tr, f, c)) {
        if (tr.onset_step < 0) tr.onset_step = k;
        if (k - tr.onset_step >= tr.hold_steps) {
          tr.event_step = tr.onset_step;
          tr.done = true;
        }
      } else {
        tr.onset_step = -1;
      }
      continue;
    }
    if (k < tr.from_step || k > tr.to_step) continue;
    switch (e.kind) {
      case ExpectKind::kNoFall: {
        tr.hi.offer(f.tilt_deg, t, 0);
        if (std::isnan(tr.fall_t_s) && (f.base_contact || f.tilt_deg > e.fall_tilt_deg)) {
          tr.fall_t_s = t;
          tr.fall_by_contact = f.base_contact;
          tr.fall_tilt_deg = f.tilt_deg;
        }
        break;
      }
      case ExpectKind::kDistance:
        if (k == tr.from_step) tr.p0 = f.p_m;
        tr.p1 = f.p_m;
        break;
      case ExpectKind::kHeadingChange:
        if (k == tr.from_step) tr.yaw0 = f.yaw_unwrapped_rad;
        tr.yaw1 = f.yaw_unwrapped_rad;
        break;
      case ExpectKind::kHeight:
        tr.hi.offer(f.height_m, t, 0);
        tr.lo.offer(-f.height_m, t, 0);
        break;
      case ExpectKind::kMaxTilt:
        tr.hi.offer(f.tilt_deg, t, 0);
        break;
      case ExpectKind::kMaxStanceSlip:
        // Slip of each paw's contact point since its stance phase began (or the window did).
        tr.hi.offer(0.0, t, -1);
        if (!slip) break;
        for (size_t i = 0; i < tr.slip_m.size(); ++i) {
          if (!slip->in_stance(i)) {
            tr.slip_m[i] = 0.0;
            continue;
          }
          tr.slip_m[i] += slip->speed(i) * dt_s;
          tr.hi.offer(tr.slip_m[i], t, static_cast<int>(i));
        }
        break;
      case ExpectKind::kMaxTrackingError:
        if (r) {
          // Servos with a pulse only: a limp servo has no target.
          for (int ch = 0; ch < kNumServos; ++ch)
            if (r->pulse_us[ch] > 0.0) tr.hi.offer(std::abs(r->target_rad[ch] - r->angle_rad[ch]) * kRadToDeg, t, ch);
        } else {
          const std::vector<double>& target = sim.hold().target;
          for (size_t j = 0; j < pd_joints.size(); ++j)
            tr.hi.offer(std::abs(target[pd_joints[j]] - robot.joint_position(pd_joints[j])) * kRadToDeg, t,
                        static_cast<int>(j));
        }
        break;
      case ExpectKind::kMaxPawCompression:
        for (int l = 0; l < kNumLegs; ++l) tr.hi.offer(r->paw_compression_m[l], t, l);
        break;
      case ExpectKind::kMaxServoCurrent:
        for (int ch = 0; ch < kNumServos; ++ch) tr.hi.offer(std::abs(r->current_A[ch]), t, ch);
        break;
      case ExpectKind::kSignal: {
        double v = 0.0;
        if (e.signal == ExpectSignal::kLinkZ) {
          const Eigen::Vector3d p = robot.link_pose(tr.link).translation();
          const double ground = sim.world().terrain_height(p.x(), p.y());
          v = p.z() - (std::isfinite(ground) ? ground : 0.0);
        } else {
          v = signal_now(e.signal, f, r, c);
        }
        tr.hi.offer(v, t, 0);
        tr.lo.offer(-v, t, 0);
        tr.sum += v;
        ++tr.samples;
        tr.last = v;
        break;
      }
      case ExpectKind::kEvent:
        break;
    }
  }
}

ExpectationResult ExpectationTracker::Impl::result(const Track& tr) const {
  const Expectation& e = tr.e;
  ExpectationResult res;
  res.name = e.name;
  res.kind = to_string(e.kind);
  res.line = e.line;
  res.at_s = e.to_s;
  const bool whole = e.from_s == 0.0 && e.to_s == duration_s;
  const std::string window = whole ? "" : " over [" + fmt_t(e.from_s) + ", " + fmt_t(e.to_s) + "] s";
  const auto at = [](const Peak& p) { return "at t = " + fmt_t(p.t_s) + " s"; };
  // A maximum against an upper bound, with where and when it was reached.
  const auto peak = [&](const char* metric, const char* unit, const std::vector<std::string>& where) {
    res.metric = metric;
    res.unit = unit;
    if (tr.hi.which < 0 && tr.hi.value <= 0.0) {  // nothing sampled: no servo had a pulse, no paw stood
      res.value = 0.0;
      res.passed = true;
      res.reason = std::string(metric) + ": nothing to measure" + window + " (no servo with a pulse, no paw in stance)";
      return;
    }
    res.value = tr.hi.value;
    res.at_s = tr.hi.t_s;
    res.passed = within(e, res.value);
    const std::string who =
        tr.hi.which >= 0 && tr.hi.which < static_cast<int>(where.size()) ? where[tr.hi.which] + " " : "";
    res.reason = std::string(metric) + " " + with_unit(res.value, unit) + (res.passed ? " <= " : " > ") +
                 with_unit(e.max, unit) + " (" + who + at(tr.hi) + ")" + window;
  };

  switch (e.kind) {
    case ExpectKind::kNoFall:
      res.metric = "max tilt";
      res.unit = "deg";
      res.value = tr.hi.value;
      res.passed = std::isnan(tr.fall_t_s);
      if (res.passed) {
        res.at_s = tr.hi.t_s;
        res.reason = "no fall: the base touched nothing, max tilt " + with_unit(res.value, "deg") +
                     " <= " + with_unit(e.fall_tilt_deg, "deg") + window;
      } else {
        res.at_s = tr.fall_t_s;
        res.reason = "fell at t = " + fmt_t(tr.fall_t_s) + " s: " +
                     (tr.fall_by_contact
                          ? "the base touched the ground (tilt " + with_unit(tr.fall_tilt_deg, "deg") + ")"
                          : "tilt " + with_unit(tr.fall_tilt_deg, "deg") + " > " + with_unit(e.fall_tilt_deg, "deg")) +
                     window;
      }
      break;
    case ExpectKind::kDistance: {
      const Eigen::Vector3d d = tr.p1 - tr.p0;
      const double a = e.direction_deg / kRadToDeg;
      res.unit = "m";
      res.value = e.has_direction ? d.x() * std::cos(a) + d.y() * std::sin(a) : d.head<2>().norm();
      res.metric = e.has_direction ? "displacement along " + fmt(e.direction_deg) + " deg" : "horizontal distance";
      res.passed = within(e, res.value);
      res.reason = "moved " + with_unit(res.value, "m") +
                   (e.has_direction ? " along " + fmt(e.direction_deg) + " deg" : " horizontally") + window + ", " +
                   verdict(e, res.value, "m");
      break;
    }
    case ExpectKind::kHeadingChange:
      res.metric = "heading change";
      res.unit = "deg";
      res.value = (tr.yaw1 - tr.yaw0) * kRadToDeg;
      res.passed = within(e, res.value);
      res.reason = "heading changed " + with_unit(res.value, "deg") + window + ", " + verdict(e, res.value, "deg");
      break;
    case ExpectKind::kHeight: {
      // The extreme nearest to (or furthest beyond) a bound.
      const double lo = -tr.lo.value, hi = tr.hi.value;
      const bool use_lo = e.has_min && (!e.has_max || lo - e.min <= e.max - hi);
      const Peak& p = use_lo ? tr.lo : tr.hi;
      res.metric = use_lo ? "min height" : "max height";
      res.unit = "m";
      res.value = use_lo ? lo : hi;
      res.at_s = p.t_s;
      res.passed = within(e, lo) && within(e, hi);
      const std::string range = "range [" + fmt(lo) + ", " + fmt(hi) + "] m";
      res.reason = res.passed ? "height " + range + window + ", " + verdict(e, res.value, "m")
                              : "height " + with_unit(res.value, "m") + " " + verdict(e, res.value, "m") + " (" +
                                    at(p) + "; " + range + ")" + window;
      break;
    }
    case ExpectKind::kMaxTilt:
      peak("max tilt", "deg", {});
      break;
    case ExpectKind::kMaxStanceSlip:
      peak("max stance slip", "m", foot_names);
      break;
    case ExpectKind::kMaxTrackingError:
      peak("max tracking error", "deg", channel_names);
      break;
    case ExpectKind::kMaxPawCompression:
      peak("max paw compression", "m", paw_names);
      break;
    case ExpectKind::kMaxServoCurrent:
      peak("max servo current", "A", channel_names);
      break;
    case ExpectKind::kEvent: {
      const std::string ev = to_string(e.event);
      const std::string trig = e.after == ExpectTrigger::kTime
                                   ? "t = " + fmt_t(e.trigger_s) + " s"
                                   : trigger_text[static_cast<int>(e.after)] + " at " + fmt_t(e.trigger_s) + " s";
      const std::string held = tr.hold_steps > 0 ? " (held " + fmt_t(kStoppedHold_s) + " s)" : "";
      res.metric = ev + " delay after " +
                   (e.after == ExpectTrigger::kTime ? "t = " + fmt_t(e.trigger_s) + " s"
                                                    : trigger_text[static_cast<int>(e.after)]);
      res.unit = "s";
      const double deadline_s = static_cast<double>(tr.deadline_step) * dt_s;
      if (tr.event_step >= 0) {
        res.at_s = static_cast<double>(tr.event_step) * dt_s;
        res.value = res.at_s - e.trigger_s;
        res.passed = tr.event_step <= tr.deadline_step;
        res.reason =
            ev + held + " at t = " + fmt_t(res.at_s) + " s, " + fmt_t(res.value) + " s after " + trig +
            (res.passed ? " (within " : " (later than ") + fmt_t(e.within_s) + " s" +
            (deadline_s < e.trigger_s + e.within_s - 0.5 * dt_s ? "; window ends " + fmt_t(e.to_s) + " s)" : ")");
      } else {
        res.value = kNaN;
        res.at_s = kNaN;
        res.passed = false;
        res.reason = "no " + ev + held + " within " + fmt_t(e.within_s) + " s after " + trig +
                     (tr.onset_step >= 0 ? " (" + ev + " from t = " + fmt_t(static_cast<double>(tr.onset_step) * dt_s) +
                                               " s until the run ended, shorter than the hold)"
                                         : " (never until the run's end)");
      }
      break;
    }
    case ExpectKind::kSignal: {
      const std::string sig = to_string(e.signal);
      const std::string unit = kExpectSignalUnits[static_cast<size_t>(e.signal)];
      res.metric = std::string(to_string(e.stat)) + " " + sig;
      res.unit = unit;
      switch (e.stat) {
        case ExpectStat::kMax:
          res.value = tr.hi.value;
          res.at_s = tr.hi.t_s;
          break;
        case ExpectStat::kMin:
          res.value = -tr.lo.value;
          res.at_s = tr.lo.t_s;
          break;
        case ExpectStat::kMean:
          res.value = tr.samples > 0 ? tr.sum / static_cast<double>(tr.samples) : kNaN;
          break;
        case ExpectStat::kFinal:
          res.value = tr.last;
          break;
      }
      res.passed = within(e, res.value);
      const bool extreme = e.stat == ExpectStat::kMax || e.stat == ExpectStat::kMin;
      res.reason = res.metric + " " + with_unit(res.value, unit) +
                   (extreme ? " (at t = " + fmt_t(res.at_s) + " s)" : "") + window + ", " + verdict(e, res.value, unit);
      break;
    }
  }
  return res;
}

bool ExpectationTracker::failed_so_far() const {
  const Impl& m = *impl_;
  for (const Track& tr : m.tracks) {
    const Expectation& e = tr.e;
    bool settled = false;  // the verdict can no longer change
    switch (e.kind) {
      case ExpectKind::kNoFall:
      case ExpectKind::kHeight:
      case ExpectKind::kMaxTilt:
      case ExpectKind::kMaxStanceSlip:
      case ExpectKind::kMaxTrackingError:
      case ExpectKind::kMaxPawCompression:
      case ExpectKind::kMaxServoCurrent:
        settled = m.last_step >= tr.from_step;  // a bound once exceeded stays exceeded
        break;
      case ExpectKind::kSignal:  // a maximum above its max, or a minimum below its min
        settled = m.last_step >= tr.from_step && ((e.stat == ExpectStat::kMax && e.has_max && !e.has_min) ||
                                                  (e.stat == ExpectStat::kMin && e.has_min && !e.has_max));
        break;
      case ExpectKind::kEvent:  // the deadline has passed
        settled = m.last_step > tr.deadline_step;
        break;
      default:
        settled = m.last_step >= tr.to_step;
        break;
    }
    if (settled && !m.result(tr).passed) return true;
  }
  return false;
}

std::vector<ExpectationResult> ExpectationTracker::results() const {
  std::vector<ExpectationResult> out;
  for (const Track& tr : impl_->tracks) out.push_back(impl_->result(tr));
  return out;
}

}  // namespace hyperdog::sim
