// `event`: metric the delay from the trigger to the event [s]. The event is watched from its
// trigger until it has happened (held kStoppedHold_s for stopped and standing), also past the
// deadline, to report how late.

#include "sim/expect/kinds/event.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/expect/kind.hpp"
#include "sim/expect/kinds/no_fall.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run)
      : ExpectationMonitor(e, run),
        p_(e_.params_as<EventParams>()),
        deadline_step_(std::min<int64_t>(std::llround(event_deadline_s(p_, e_.to_s) / run.dt_s), to_step_)),
        hold_steps_(std::llround(event_hold_s(p_.event) / run.dt_s)) {
    from_step_ = std::llround(p_.trigger_s / run.dt_s);
  }

  void observe(const Observation& o) override {
    // Before the first step the controller has not run: its output is not yet a state.
    if ((o.initial && event_needs_controller(p_.event)) || done_ || o.step < from_step_) return;
    if (now(o)) {
      if (onset_step_ < 0) onset_step_ = o.step;
      if (o.step - onset_step_ >= hold_steps_) {
        event_step_ = onset_step_;
        done_ = true;
      }
    } else {
      onset_step_ = -1;
    }
  }
  bool settled(int64_t last_step) const override { return last_step > deadline_step_; }
  ExpectationResult result() const override {
    ExpectationResult res = base_result("s");
    const double dt_s = run_.dt_s;
    const std::string ev = to_string(p_.event);
    const std::string trig = p_.after == ExpectTrigger::kTime ? "t = " + fmt_t(p_.trigger_s) + " s"
                                                              : trigger_text() + " at " + fmt_t(p_.trigger_s) + " s";
    const std::string held = hold_steps_ > 0 ? " (held " + fmt_t(event_hold_s(p_.event)) + " s)" : "";
    res.metric = ev + " delay after " +
                 (p_.after == ExpectTrigger::kTime ? "t = " + fmt_t(p_.trigger_s) + " s" : trigger_text());
    const double deadline_s = static_cast<double>(deadline_step_) * dt_s;
    if (event_step_ >= 0) {
      res.at_s = static_cast<double>(event_step_) * dt_s;
      res.value = res.at_s - p_.trigger_s;
      res.passed = event_step_ <= deadline_step_;
      res.reason =
          ev + held + " at t = " + fmt_t(res.at_s) + " s, " + fmt_t(res.value) + " s after " + trig +
          (res.passed ? " (within " : " (later than ") + fmt_t(p_.within_s) + " s" +
          (deadline_s < p_.trigger_s + p_.within_s - 0.5 * dt_s ? "; window ends " + fmt_t(e_.to_s) + " s)" : ")");
    } else {
      res.value = kNaN;
      res.at_s = kNaN;
      res.passed = false;
      res.reason = "no " + ev + held + " within " + fmt_t(p_.within_s) + " s after " + trig +
                   (onset_step_ >= 0 ? " (" + ev + " from t = " + fmt_t(static_cast<double>(onset_step_) * dt_s) +
                                           " s until the run ended, shorter than the hold)"
                                     : " (never until the run's end)");
    }
    return res;
  }

 private:
  // Whether the event's condition holds in this step (not yet held).
  bool now(const Observation& o) const {
    using controller::FailsafeState;
    const controller::ControllerOutput* c = o.controller;
    switch (p_.event) {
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
      case ExpectEvent::kImuFault:
        return !c->imu_plausible;
      case ExpectEvent::kServoFault:
        return servo_fault(*c);
      case ExpectEvent::kFallen:
        return o.base_contact || o.tilt_deg > kFallTilt_deg;
      case ExpectEvent::kStopped:
        return stopped(o);
      case ExpectEvent::kStanding:
        return stopped(o) && paws_loaded(o) && !o.base_contact && o.tilt_deg < kStandingTilt_deg;
    }
    return false;
  }
  // A latched servo fault on the wanted channel (any when -1) of the wanted kind (any when kNone).
  bool servo_fault(const controller::ControllerOutput& c) const {
    for (int ch = 0; ch < controller::kNumJoints; ++ch) {
      const controller::ServoFaultKind k = c.servo_fault[ch];
      if (k == controller::ServoFaultKind::kNone) continue;
      if ((p_.servo < 0 || p_.servo == ch) && (p_.fault == controller::ServoFaultKind::kNone || p_.fault == k))
        return true;
    }
    return false;
  }
  static bool stopped(const Observation& o) {
    bool swinging = false;
    if (const controller::ControllerOutput* c = o.controller)
      swinging = std::any_of(c->in_swing.begin(), c->in_swing.end(), [](bool b) { return b; });
    return o.speed_mps < kStoppedSpeed_mps && std::abs(o.wz_radps) < kStoppedYawRate_radps && !swinging;
  }
  static bool paws_loaded(const Observation& o) {
    bool loaded = true;
    for (double f_N : o.foot_force_z_N) loaded = loaded && f_N > kPawLoaded_N;
    return loaded;
  }
  std::string trigger_text() const {
    switch (p_.after) {
      case ExpectTrigger::kStart:
        return "the start";
      case ExpectTrigger::kLinkLoss:
        return "link loss";
      case ExpectTrigger::kPush:
        return "the push";
      case ExpectTrigger::kTime:
        break;
    }
    return "t";
  }

  const EventParams& p_;
  const int64_t deadline_step_;  // the trigger + within_s, at most the window's end
  const int64_t hold_steps_;     // how long the condition must hold
  int64_t onset_step_ = -1;      // the condition holds since
  int64_t event_step_ = -1;      // the event (its onset) happened
  bool done_ = false;
};

// The trigger: start, link_loss, push or a time; link-loss windows and pushes are found at
// or after from_s.
void read_trigger(KindReader& r, EventParams& e) {
  YamlMap& p = r.params;
  const std::string after = p.has("after") ? p.string("after") : "start";
  double t = 0.0;
  if (after == "start") {
    e.after = ExpectTrigger::kStart;
    e.trigger_s = r.from_s;
  } else if (after == "link_loss") {
    e.after = ExpectTrigger::kLinkLoss;
    const auto& w = r.scenario.link_loss_from_s;
    auto it_w = std::find_if(w.begin(), w.end(), [&](double from_s) { return from_s >= r.from_s; });
    if (it_w == w.end())
      p.fail("after",
             "'link_loss' needs a gamepad.link_loss window starting at or after from_s (" + num(r.from_s) + " s)");
    e.trigger_s = *it_w;
  } else if (after == "push") {
    e.after = ExpectTrigger::kPush;
    double best = -1.0;
    for (double t_s : r.scenario.push_t_s)
      if (t_s >= r.from_s && (best < 0.0 || t_s < best)) best = t_s;
    if (best < 0.0) p.fail("after", "'push' needs a disturbances push at or after from_s (" + num(r.from_s) + " s)");
    e.trigger_s = best;
  } else if (YAML::convert<double>::decode(YAML::Node(after), t) && std::isfinite(t)) {
    e.after = ExpectTrigger::kTime;
    e.trigger_s = t;
    if (t < r.from_s) p.fail("after", "must be at or after from_s (" + num(r.from_s) + " s), got " + num(t));
  } else {
    p.fail("after", "must be start, link_loss, push or a time in s, got '" + after + "'");
  }
  if (e.trigger_s >= r.to_s)
    p.fail("after", "the trigger (" + num(e.trigger_s) + " s) must be before the window's end (" + num(r.to_s) + " s)");
}

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  YamlMap& p = r.params;
  auto e = std::make_shared<EventParams>();
  if (!p.has("event")) r.missing("needs event (" + join(kExpectEventNames) + ")");
  const std::string ev = p.string("event");
  const int ei = lookup(kExpectEventNames, ev);
  if (ei < 0) p.fail("event", "unknown event '" + ev + "' (known: " + join(kExpectEventNames) + ")");
  e->event = static_cast<ExpectEvent>(ei);
  if (event_needs_controller(e->event) && !r.scenario.controller_drive)
    p.fail("event", "event '" + ev +
                        "' reads the controller's state: the scenario needs the controller drive (a gamepad section)");
  // servo_fault: which servo (a channel 0..11) and which kind (dead, stuck, weak), both optional.
  if (e->event == ExpectEvent::kServoFault) {
    if (p.has("servo")) {
      const double ch = p.required_number("servo");
      if (!(ch >= 0 && ch < controller::kNumJoints && ch == std::floor(ch)))
        p.fail("servo",
               "must be a servo channel 0.." + std::to_string(controller::kNumJoints - 1) + ", got " + num(ch));
      e->servo = static_cast<int>(ch);
    }
    if (p.has("fault")) {
      const std::string f = p.string("fault");
      if (f == "dead")
        e->fault = controller::ServoFaultKind::kDead;
      else if (f == "stuck")
        e->fault = controller::ServoFaultKind::kStuck;
      else if (f == "weak")
        e->fault = controller::ServoFaultKind::kWeak;
      else
        p.fail("fault", "must be dead, stuck or weak, got '" + f + "'");
    }
  } else {
    if (p.has("servo")) p.fail("servo", "only with event servo_fault");
    if (p.has("fault")) p.fail("fault", "only with event servo_fault");
  }
  e->within_s = r.required("within_s", "event needs within_s");
  if (!(e->within_s > 0.0)) p.fail("within_s", "must be positive, got " + num(e->within_s));
  read_trigger(r, *e);
  // The run must cover the deadline and, for stopped and standing, a hold begun at it: a
  // window cut off by the run's end fails a robot that is only a little later than usual.
  // A window given an end before the run's end ends the deadline there.
  const double hold_s = event_hold_s(e->event);
  const double deadline_s = r.to_s < r.scenario.duration_s ? event_deadline_s(*e, r.to_s) : e->trigger_s + e->within_s;
  if (deadline_s + hold_s > r.scenario.duration_s + 1e-9)
    p.fail("within_s", "the deadline (" + num(deadline_s) + " s)" +
                           (hold_s > 0.0 ? " plus the " + num(hold_s) + " s hold of '" + ev + "' (until " +
                                               num(deadline_s + hold_s) + " s)"
                                         : "") +
                           " runs past the run's end (duration_s " + num(r.scenario.duration_s) +
                           " s): lengthen the run or shorten within_s");
  return e;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  const ExpectEvent ev = e.params_as<EventParams>().event;
  if (event_needs_controller(ev) && !run.controller)
    run.unmeasurable(e, std::string("event '") + to_string(ev) + "' needs the controller drive");
  if (ev == ExpectEvent::kStanding) needs.foot_forces = true;
  if (ev == ExpectEvent::kFallen || ev == ExpectEvent::kStanding) needs.contact = true;
  return std::make_unique<Monitor>(e, run);
}

constexpr const char* kKeys[] = {"event", "within_s", "after", "servo", "fault"};

}  // namespace

extern const ExpectationKind kEventKind;
constinit const ExpectationKind kEventKind = {"event", kKeys, parse, start};

}  // namespace hyperdog::sim
