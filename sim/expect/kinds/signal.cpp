// `signal`: metric `stat` of `signal` over the window, in the signal's unit.

#include "sim/expect/kinds/signal.hpp"

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run, int link)
      : ExpectationMonitor(e, run), p_(e_.params_as<SignalParams>()), link_(link) {}

  void observe(const Observation& o) override {
    // Before the first step neither the controller nor the actuators have run.
    if (o.initial && (signal_needs_controller(p_.signal) || signal_needs_twin(p_.signal))) return;
    if (!in_window(o)) return;
    const double v = p_.signal == ExpectSignal::kLinkZ ? o.link_height_m[link_] : now(o);
    hi_.offer(v, o.t_s, 0);
    lo_.offer(-v, o.t_s, 0);
    sum_ += v;
    ++samples_;
    last_ = v;
  }
  // A maximum above its max, or a minimum below its min, stays so.
  bool settled(int64_t last_step) const override {
    const Bounds& b = p_.bounds;
    return last_step >= from_step_ && ((p_.stat == ExpectStat::kMax && b.has_max && !b.has_min) ||
                                       (p_.stat == ExpectStat::kMin && b.has_min && !b.has_max));
  }
  ExpectationResult result() const override {
    ExpectationResult res = base_result(kExpectSignalUnits[static_cast<size_t>(p_.signal)]);
    const std::string sig = to_string(p_.signal);
    const std::string unit = kExpectSignalUnits[static_cast<size_t>(p_.signal)];
    res.metric = std::string(to_string(p_.stat)) + " " + sig;
    switch (p_.stat) {
      case ExpectStat::kMax:
        res.value = hi_.value;
        res.at_s = hi_.t_s;
        break;
      case ExpectStat::kMin:
        res.value = -lo_.value;
        res.at_s = lo_.t_s;
        break;
      case ExpectStat::kMean:
        res.value = samples_ > 0 ? sum_ / static_cast<double>(samples_) : kNaN;
        break;
      case ExpectStat::kFinal:
        res.value = last_;
        break;
    }
    res.passed = p_.bounds.within(res.value);
    const bool extreme = p_.stat == ExpectStat::kMax || p_.stat == ExpectStat::kMin;
    res.reason = res.metric + " " + with_unit(res.value, unit) +
                 (extreme ? " (at t = " + fmt_t(res.at_s) + " s)" : "") + window_text() + ", " +
                 verdict(p_.bounds, res.value, unit);
    return res;
  }

 private:
  double now(const Observation& o) const {
    const controller::ControllerOutput* c = o.controller;
    switch (p_.signal) {
      case ExpectSignal::kX:
        return o.p_m.x();
      case ExpectSignal::kY:
        return o.p_m.y();
      case ExpectSignal::kZ:
        return o.p_m.z();
      case ExpectSignal::kHeight:
        return o.height_m;
      case ExpectSignal::kRoll:
        return o.rpy_rad.x() * kRadToDeg;
      case ExpectSignal::kPitch:
        return o.rpy_rad.y() * kRadToDeg;
      case ExpectSignal::kYaw:
        return o.rpy_rad.z() * kRadToDeg;
      case ExpectSignal::kTilt:
        return o.tilt_deg;
      case ExpectSignal::kVx:
        return o.v_mps.x();
      case ExpectSignal::kVy:
        return o.v_mps.y();
      case ExpectSignal::kVz:
        return o.v_mps.z();
      case ExpectSignal::kSpeed:
        return o.speed_mps;
      case ExpectSignal::kYawRate:
        return o.wz_radps * kRadToDeg;
      case ExpectSignal::kLinkZ:  // per link: read in observe()
        return kNaN;
      case ExpectSignal::kBatteryV:
        return o.battery_V;
      case ExpectSignal::kBatterySoc:
        return o.battery_soc;
      case ExpectSignal::kBatteryCurrent:
        return o.battery_current_A;
      case ExpectSignal::kEnergy:
        return o.energy_J;
      case ExpectSignal::kCmdVx:
        return c->vx_mps;
      case ExpectSignal::kCmdVy:
        return c->vy_mps;
      case ExpectSignal::kCmdYawRate:
        return c->yaw_rate_radps * kRadToDeg;
    }
    return kNaN;
  }

  const SignalParams& p_;
  const int link_;                  // link_z_m: ModelSpec link index
  Peak hi_, lo_;                    // lo_ holds the negated minimum
  double sum_ = 0.0, last_ = kNaN;  // for mean and final
  int64_t samples_ = 0;
};

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  YamlMap& p = r.params;
  auto e = std::make_shared<SignalParams>();
  if (!p.has("signal")) r.missing("needs signal (" + join(kExpectSignalNames) + ")");
  const std::string name = p.string("signal");
  const int si = lookup(kExpectSignalNames, name);
  if (si < 0) p.fail("signal", "unknown signal '" + name + "' (known: " + join(kExpectSignalNames) + ")");
  e->signal = static_cast<ExpectSignal>(si);
  if (signal_needs_controller(e->signal) && !r.scenario.controller_drive)
    p.fail("signal", "signal '" + name +
                         "' is the controller's command: the scenario needs the controller drive (a gamepad section)");
  if (e->signal == ExpectSignal::kLinkZ) {
    if (!p.has("link")) r.missing("signal link_z_m needs link (a link of the model)");
    e->link = p.string("link");
  } else if (p.has("link")) {
    p.fail("link", "only the link_z_m signal takes a link");
  }
  if (!p.has("stat")) r.missing("needs stat (" + join(kExpectStatNames) + ")");
  const std::string stat = p.string("stat");
  const int st = lookup(kExpectStatNames, stat);
  if (st < 0) p.fail("stat", "unknown stat '" + stat + "' (known: " + join(kExpectStatNames) + ")");
  e->stat = static_cast<ExpectStat>(st);
  e->bounds = r.bounds("min", "max");
  return e;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  const SignalParams& p = e.params_as<SignalParams>();
  if (signal_needs_twin(p.signal) && !run.twin) run.unmeasurable(e, kNeedsTwin);
  if (signal_needs_controller(p.signal) && !run.controller)
    run.unmeasurable(e, "needs the controller drive (a gamepad section)");
  if (p.signal == ExpectSignal::kHeight) needs.height = true;
  int link = -1;
  if (p.signal == ExpectSignal::kLinkZ) {
    for (size_t l = 0; l < run.links.size(); ++l)
      if (run.links[l] == p.link) link = static_cast<int>(l);
    if (link < 0) run.unmeasurable(e, "link '" + p.link + "' is not a link of model '" + run.model_name + "'");
    needs.links.push_back(link);
  }
  if (p.signal == ExpectSignal::kRoll || p.signal == ExpectSignal::kPitch || p.signal == ExpectSignal::kYaw)
    needs.rpy = true;
  return std::make_unique<Monitor>(e, run, link);
}

constexpr const char* kKeys[] = {"signal", "stat", "min", "max", "link"};

}  // namespace

extern const ExpectationKind kSignalKind;
constinit const ExpectationKind kSignalKind = {"signal", kKeys, parse, start};

}  // namespace hyperdog::sim
