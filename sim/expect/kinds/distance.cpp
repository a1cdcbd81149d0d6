// `distance`: the base's displacement from the window's first step to its last, projected on
// direction_deg, or its horizontal length [m].

#include "sim/expect/kinds/distance.hpp"

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run) : ExpectationMonitor(e, run), p_(e_.params_as<DistanceParams>()) {}

  void observe(const Observation& o) override {
    if (!in_window(o)) return;
    if (o.step == from_step_) p0_ = o.p_m;
    p1_ = o.p_m;
  }
  bool settled(int64_t last_step) const override { return last_step >= to_step_; }
  ExpectationResult result() const override {
    ExpectationResult res = base_result("m");
    const Eigen::Vector3d d = p1_ - p0_;
    const double a = p_.direction_deg / kRadToDeg;
    res.value = p_.has_direction ? d.x() * std::cos(a) + d.y() * std::sin(a) : d.head<2>().norm();
    const std::string along = p_.has_direction ? " along " + fmt(p_.direction_deg) + " deg" : " horizontally";
    res.metric = p_.has_direction ? "displacement" + along : "horizontal distance";
    res.passed = p_.bounds.within(res.value);
    res.reason =
        "moved " + with_unit(res.value, "m") + along + window_text() + ", " + verdict(p_.bounds, res.value, "m");
    return res;
  }

 private:
  const DistanceParams& p_;
  Eigen::Vector3d p0_ = Eigen::Vector3d::Zero(), p1_ = Eigen::Vector3d::Zero();  // base origin, first and last [m]
};

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  auto p = std::make_shared<DistanceParams>();
  p->bounds = r.bounds("min_m", "max_m");
  if (p->bounds.has_max && p->bounds.max < 0.0 && !r.params.has("direction_deg"))
    r.params.fail("max_m", "the horizontal distance is >= 0: max_m must be >= 0");
  p->has_direction = r.params.has("direction_deg");
  p->direction_deg = r.params.number("direction_deg", 0.0);
  return p;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds&) {
  return std::make_unique<Monitor>(e, run);
}

constexpr const char* kKeys[] = {"min_m", "max_m", "direction_deg"};

}  // namespace

extern const ExpectationKind kDistanceKind;
constinit const ExpectationKind kDistanceKind = {"distance", kKeys, parse, start};

}  // namespace hyperdog::sim
