// The scenario file's `expect` section: every kind parses into its parameters, and every bad
// input is a ScenarioError naming the file, the line and the key.

#include <gtest/gtest.h>

#include <string>
#include <typeinfo>

#include "sim/expect/kinds/distance.hpp"
#include "sim/expect/kinds/event.hpp"
#include "sim/expect/kinds/no_fall.hpp"
#include "sim/expect/kinds/signal.hpp"
#include "sim/scenario/expectation_yaml.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {
namespace {

// Lines 1-2; the expect list starts on line 4.
const std::string kHead = std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 10\n";
// Lines 1-8 with the controller drive and a link loss at 3 s; the expect list starts on line 10.
const std::string kPadHead = kHead +
                             "gamepad:\n"
                             "  events:\n"
                             "    - {t: 0.5, tap: start}\n"
                             "  link_loss:\n"
                             "    - {from_s: 3, to_s: 4}\n"
                             "    - {from_s: 6, to_s: 7}\n";

Scenario parse(const std::string& body, const std::string& head = kHead) {
  return parse_scenario(head + "expect:\n" + body, "exp.yaml");
}

std::string error_of(const std::string& body, const std::string& head = kHead) {
  try {
    parse(body, head);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

#define EXPECT_ERROR(body, where, what)                   \
  do {                                                    \
    const std::string msg = error_of(body);               \
    EXPECT_NE(msg.find(where), std::string::npos) << msg; \
    EXPECT_NE(msg.find(what), std::string::npos) << msg;  \
  } while (0)

#define EXPECT_PAD_ERROR(body, where, what)               \
  do {                                                    \
    const std::string msg = error_of(body, kPadHead);     \
    EXPECT_NE(msg.find(where), std::string::npos) << msg; \
    EXPECT_NE(msg.find(what), std::string::npos) << msg;  \
  } while (0)

TEST(ExpectationYaml, EveryKindOfTheSchemaParses) {
  const Scenario s = parse(
      "  - no_fall: {}\n"
      "  - distance: {min_m: 0.8, max_m: 2.0, direction_deg: 90, from_s: 2, to_s: 8}\n"
      "  - heading_change: {min_deg: 80, max_deg: 100}\n"
      "  - height: {min_m: 0.20, max_m: 0.24, from_s: 2}\n"
      "  - max_tilt: {max_deg: 10}\n"
      "  - max_stance_slip: {max_m: 0.01}\n"
      "  - max_tracking_error: {max_deg: 8}\n"
      "  - max_paw_compression: {max_m: 0.009}\n"
      "  - max_servo_current: {max_A: 2.5}\n"
      "  - event: {event: stopped, within_s: 1.5, after: link_loss, from_s: 5}\n"
      "  - signal: {signal: roll_deg, stat: max, min: 8, from_s: 3, to_s: 5}\n"
      "  - distance: {max_m: 0.3, name: no_drift}\n"
      "  - event: {event: failsafe, within_s: 1, after: link_loss}\n"
      "  - event: {event: walking, within_s: 2, after: 1.5}\n",
      kPadHead);
  ASSERT_EQ(s.expectations.size(), 14u);
  const auto& e = s.expectations;
  EXPECT_EQ(e[0].kind_name(), "no_fall");
  EXPECT_EQ(e[0].name, "no_fall");
  EXPECT_EQ(e[0].line, 10);
  EXPECT_EQ(e[0].from_s, 0.0);
  EXPECT_EQ(e[0].to_s, 10.0);  // the run's end
  EXPECT_EQ(e[0].params_as<NoFallParams>().tilt_deg, 60.0);
  EXPECT_EQ(e[1].kind_name(), "distance");
  EXPECT_EQ(e[1].name, "distance_1");  // repeated kind
  const auto& d1 = e[1].params_as<DistanceParams>();
  EXPECT_TRUE(d1.bounds.has_min && d1.bounds.has_max && d1.has_direction);
  EXPECT_EQ(d1.bounds.min, 0.8);
  EXPECT_EQ(d1.bounds.max, 2.0);
  EXPECT_EQ(d1.direction_deg, 90.0);
  EXPECT_EQ(e[1].from_s, 2.0);
  EXPECT_EQ(e[1].to_s, 8.0);
  EXPECT_EQ(e[2].kind_name(), "heading_change");
  EXPECT_EQ(e[3].kind_name(), "height");
  EXPECT_EQ(e[3].from_s, 2.0);
  EXPECT_EQ(e[4].kind_name(), "max_tilt");
  EXPECT_THROW(e[4].params_as<BoundsParams>(), std::bad_cast);  // a maximum only: no min
  EXPECT_EQ(e[4].params_as<MaxParams>().max, 10.0);
  EXPECT_EQ(e[5].kind_name(), "max_stance_slip");
  EXPECT_EQ(e[6].kind_name(), "max_tracking_error");
  EXPECT_EQ(e[7].kind_name(), "max_paw_compression");
  EXPECT_EQ(e[8].kind_name(), "max_servo_current");
  EXPECT_EQ(e[8].params_as<MaxParams>().max, 2.5);
  EXPECT_EQ(e[9].kind_name(), "event");
  EXPECT_EQ(e[9].name, "event_1");
  const auto& ev9 = e[9].params_as<EventParams>();
  EXPECT_EQ(ev9.event, ExpectEvent::kStopped);
  EXPECT_EQ(ev9.after, ExpectTrigger::kLinkLoss);
  EXPECT_EQ(ev9.trigger_s, 6.0);  // the first link loss at or after from_s
  EXPECT_EQ(ev9.within_s, 1.5);
  EXPECT_EQ(e[10].kind_name(), "signal");
  const auto& sig10 = e[10].params_as<SignalParams>();
  EXPECT_EQ(sig10.signal, ExpectSignal::kRoll);
  EXPECT_EQ(sig10.stat, ExpectStat::kMax);
  EXPECT_TRUE(sig10.bounds.has_min && !sig10.bounds.has_max);
  EXPECT_EQ(e[11].name, "no_drift");
  EXPECT_FALSE(e[11].params_as<DistanceParams>().has_direction);
  EXPECT_EQ(e[12].params_as<EventParams>().trigger_s, 3.0);
  EXPECT_EQ(e[12].params_as<EventParams>().event, ExpectEvent::kFailsafe);
  EXPECT_EQ(e[13].params_as<EventParams>().after, ExpectTrigger::kTime);
  EXPECT_EQ(e[13].params_as<EventParams>().trigger_s, 1.5);
  EXPECT_EQ(e[13].name, "event_3");
}

TEST(ExpectationYaml, NoParametersAndDefaults) {
  const Scenario s =
      parse("  - no_fall:\n  - event: {event: stopped, within_s: 1}\n  - no_fall: {tilt_deg: 45, name: upright}\n");
  ASSERT_EQ(s.expectations.size(), 3u);
  EXPECT_EQ(s.expectations[0].name, "no_fall_1");
  EXPECT_EQ(s.expectations[1].params_as<EventParams>().after, ExpectTrigger::kStart);
  EXPECT_EQ(s.expectations[1].params_as<EventParams>().trigger_s, 0.0);
  EXPECT_EQ(s.expectations[2].params_as<NoFallParams>().tilt_deg, 45.0);
  EXPECT_TRUE(parse_scenario(kHead, "exp.yaml").expectations.empty());
}

TEST(ExpectationYaml, PushTriggerNeedsAPush) {
  // Pushes come from the disturbances section; here they are put in by hand.
  Scenario s;
  s.path = "exp.yaml";
  s.duration_s = 5.0;
  const char* text = "expect:\n  - event: {event: fallen, within_s: 1, after: push, from_s: 1.5}\n";
  {
    YamlMap top(YAML::Load(text), "exp.yaml", "");
    try {
      read_expectations(top, s);
      ADD_FAILURE() << "no error without a push";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("exp.yaml:2: key 'expect[0].event.after': 'push' needs"), std::string::npos)
          << e.what();
    }
  }
  Push early, late;
  early.t_s = 1.0;
  late.t_s = 2.0;
  s.disturbances.pushes = {early, late};
  YamlMap top(YAML::Load(text), "exp.yaml", "");
  read_expectations(top, s);
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(s.expectations[0].params_as<EventParams>().after, ExpectTrigger::kPush);
  EXPECT_EQ(s.expectations[0].params_as<EventParams>().trigger_s, 2.0);
}

TEST(ExpectationYaml, ListAndItemShape) {
  EXPECT_ERROR("  max_tilt: 3\n", "exp.yaml:4: key 'expect'", "must be a list");
  EXPECT_ERROR("  - max_tilt: {max_deg: 1}\n    no_fall: {}\n", "exp.yaml:4: key 'expect[0]'", "one key, the kind");
  EXPECT_ERROR("  - 5\n", "exp.yaml:4: key 'expect[0]'", "one key, the kind");
  EXPECT_ERROR("  - max_tilt: 5\n", "exp.yaml:4: key 'expect[0].max_tilt'", "must be a map");
}

TEST(ExpectationYaml, UnknownKindListsTheKnownOnes) {
  EXPECT_ERROR("  - no_fall: {}\n  - max_speed: {max_mps: 1}\n", "exp.yaml:5: key 'expect[1].max_speed'",
               "unknown expectation kind 'max_speed' (known: no_fall, distance, heading_change, height, max_tilt, "
               "max_stance_slip, max_tracking_error, max_paw_compression, max_servo_current, event, signal, "
               "speed_ratio, heading_drift, mean_stance_slip, min_swing_clearance)");
}

TEST(ExpectationYaml, UnknownKeyAtItsLine) {
  EXPECT_ERROR("  - max_tilt:\n      max_deg: 5\n      max_dge: 6\n", "exp.yaml:6: key 'expect[0].max_tilt.max_dge'",
               "unknown key (max_tilt takes name, from_s, to_s, max_deg)");
  EXPECT_ERROR("  - distance: {min_m: 1, direction: 0}\n", "exp.yaml:4: key 'expect[0].distance.direction'",
               "unknown key");
}

TEST(ExpectationYaml, BoundsAreRequiredWhereTheyMakeSense) {
  EXPECT_ERROR("  - max_tilt: {}\n", "exp.yaml:4: key 'expect[0].max_tilt.max_deg'",
               "missing (max_tilt needs a bound)");
  EXPECT_ERROR("  - max_tilt:\n", "exp.yaml:4: key 'expect[0].max_tilt.max_deg'", "missing");
  EXPECT_ERROR("  - max_stance_slip: {}\n", "key 'expect[0].max_stance_slip.max_m'", "missing");
  EXPECT_ERROR("  - max_tracking_error: {}\n", "key 'expect[0].max_tracking_error.max_deg'", "missing");
  EXPECT_ERROR("  - max_paw_compression: {}\n", "key 'expect[0].max_paw_compression.max_m'", "missing");
  EXPECT_ERROR("  - max_servo_current: {max_a: 1}\n", "key 'expect[0].max_servo_current.max_a'", "unknown key");
  EXPECT_ERROR("  - max_servo_current: {}\n", "key 'expect[0].max_servo_current.max_A'", "missing");
  EXPECT_ERROR("  - distance: {direction_deg: 0}\n", "exp.yaml:4: key 'expect[0].distance'", "needs min_m or max_m");
  EXPECT_ERROR("  - heading_change: {}\n", "key 'expect[0].heading_change'", "needs min_deg or max_deg");
  EXPECT_ERROR("  - height: {from_s: 1}\n", "key 'expect[0].height'", "needs min_m or max_m");
  EXPECT_ERROR("  - signal: {signal: z_m, stat: mean}\n", "key 'expect[0].signal'", "needs min or max");
}

TEST(ExpectationYaml, BoundValues) {
  EXPECT_ERROR("  - distance: {min_m: 2, max_m: 1}\n", "exp.yaml:4: key 'expect[0].distance.max_m'",
               "must be >= min_m (2)");
  EXPECT_ERROR("  - height:\n      min_m: 0.3\n      max_m: 0.2\n", "exp.yaml:6: key 'expect[0].height.max_m'",
               "must be >= min_m");
  EXPECT_ERROR("  - signal: {signal: z_m, stat: max, min: 1, max: 0}\n", "key 'expect[0].signal.max'",
               "must be >= min");
  EXPECT_ERROR("  - max_tilt: {max_deg: -1}\n", "key 'expect[0].max_tilt.max_deg'", "must be in [0, 180]");
  EXPECT_ERROR("  - max_tilt: {max_deg: 200}\n", "key 'expect[0].max_tilt.max_deg'", "must be in [0, 180]");
  EXPECT_ERROR("  - max_servo_current: {max_A: -0.5}\n", "key 'expect[0].max_servo_current.max_A'", "must be in [0,");
  EXPECT_ERROR("  - max_tilt: {max_deg: ten}\n", "key 'expect[0].max_tilt.max_deg'", "must be a number");
  EXPECT_ERROR("  - distance: {max_m: -1}\n", "key 'expect[0].distance.max_m'", "horizontal distance is >= 0");
  EXPECT_ERROR("  - no_fall: {tilt_deg: 0}\n", "key 'expect[0].no_fall.tilt_deg'", "must be in (0, 180]");
}

TEST(ExpectationYaml, Windows) {
  EXPECT_ERROR("  - max_tilt: {max_deg: 5, from_s: 3, to_s: 2}\n", "exp.yaml:4: key 'expect[0].max_tilt.to_s'",
               "needs from_s < to_s");
  EXPECT_ERROR("  - max_tilt: {max_deg: 5, from_s: 3, to_s: 3}\n", "key 'expect[0].max_tilt.to_s'",
               "needs from_s < to_s");
  EXPECT_ERROR("  - max_tilt: {max_deg: 5, to_s: 11}\n", "key 'expect[0].max_tilt.to_s'", "must be <= duration_s (10)");
  EXPECT_ERROR("  - max_tilt: {max_deg: 5, from_s: -1}\n", "key 'expect[0].max_tilt.from_s'",
               "must be in [0, duration_s)");
  EXPECT_ERROR("  - max_tilt: {max_deg: 5, from_s: 10}\n", "key 'expect[0].max_tilt.from_s'",
               "must be in [0, duration_s)");
}

TEST(ExpectationYaml, Names) {
  EXPECT_ERROR("  - max_tilt: {max_deg: 5, name: a}\n  - no_fall: {name: a}\n",
               "exp.yaml:5: key 'expect[1].no_fall.name'", "duplicate expectation name 'a' (also line 4");
  EXPECT_ERROR("  - max_tilt: {max_deg: 5, name: no_fall}\n  - no_fall: {}\n",
               "exp.yaml:5: key 'expect[1].no_fall.name'", "duplicate expectation name 'no_fall'");
  EXPECT_ERROR("  - max_tilt: {max_deg: 5, name: ''}\n", "key 'expect[0].max_tilt.name'", "must not be empty");
}

TEST(ExpectationYaml, Events) {
  EXPECT_ERROR("  - event: {within_s: 1}\n", "exp.yaml:4: key 'expect[0].event'", "needs event (failsafe,");
  EXPECT_ERROR("  - event: {event: stopped}\n", "key 'expect[0].event.within_s'", "missing (event needs within_s)");
  EXPECT_ERROR("  - event: {event: stoped, within_s: 1}\n", "exp.yaml:4: key 'expect[0].event.event'",
               "unknown event 'stoped' (known: failsafe, link_hold, link_lost, fall_detected, servos_off, active, "
               "walking, not_walking, imu_fault, servo_fault, fallen, stopped, standing)");
  EXPECT_ERROR("  - event: {event: stopped, within_s: 0}\n", "key 'expect[0].event.within_s'", "must be positive");
  EXPECT_ERROR("  - event: {event: stopped, within_s: 1, after: later}\n", "key 'expect[0].event.after'",
               "must be start, link_loss, push or a time in s, got 'later'");
  EXPECT_ERROR("  - event: {event: stopped, within_s: 1, after: 2, from_s: 3}\n", "key 'expect[0].event.after'",
               "must be at or after from_s");
  EXPECT_ERROR("  - event: {event: stopped, within_s: 1, after: 5, to_s: 4}\n", "key 'expect[0].event.after'",
               "must be before the window's end");
  EXPECT_ERROR("  - event: {event: stopped, within_s: 1, after: push}\n", "key 'expect[0].event.after'",
               "'push' needs");
}

// A deadline the run cannot cover would fail a robot that is only a little late: the whole
// window, and for stopped and standing the hold begun at its deadline, must lie inside the run.
TEST(ExpectationYaml, EventWindowMustFitInTheRun) {
  EXPECT_ERROR("  - event: {event: stopped, within_s: 1.5, after: 9}\n", "exp.yaml:4: key 'expect[0].event.within_s'",
               "the deadline (10.5 s) plus the 0.3 s hold of 'stopped' (until 10.8 s) runs past the run's end "
               "(duration_s 10 s)");
  EXPECT_ERROR("  - event: {event: standing, within_s: 0.8, after: 9}\n", "key 'expect[0].event.within_s'",
               "(until 10.1 s) runs past the run's end");
  EXPECT_EQ(error_of("  - event: {event: stopped, within_s: 0.7, after: 9}\n"), "no error");
  EXPECT_EQ(error_of("  - event: {event: fallen, within_s: 1, after: 9}\n"), "no error");
  EXPECT_ERROR("  - event: {event: fallen, within_s: 1.5, after: 9}\n", "key 'expect[0].event.within_s'",
               "the deadline (10.5 s) runs past the run's end (duration_s 10 s)");
  // An explicit window end before the run's end is the deadline: its hold must fit.
  EXPECT_EQ(error_of("  - event: {event: stopped, within_s: 3, after: 5, to_s: 7}\n"), "no error");
}

TEST(ExpectationYaml, ServoFaultEventNamesAChannelAndAKind) {
  EXPECT_EQ(error_of("  - event: {event: servo_fault, servo: 2, fault: dead, within_s: 0.3}\n", kPadHead), "no error");
  EXPECT_EQ(error_of("  - event: {event: servo_fault, within_s: 0.3}\n", kPadHead), "no error");
  EXPECT_PAD_ERROR("  - event: {event: servo_fault, servo: 12, within_s: 0.3}\n", "key 'expect[0].event.servo'",
                   "must be a servo channel 0..11, got 12");
  EXPECT_PAD_ERROR("  - event: {event: servo_fault, servo: 1.5, within_s: 0.3}\n", "key 'expect[0].event.servo'",
                   "must be a servo channel 0..11");
  EXPECT_PAD_ERROR("  - event: {event: servo_fault, fault: broken, within_s: 0.3}\n", "key 'expect[0].event.fault'",
                   "must be dead, stuck or weak, got 'broken'");
  EXPECT_ERROR("  - event: {event: stopped, servo: 2, within_s: 0.3}\n", "key 'expect[0].event.servo'",
               "only with event servo_fault");
  EXPECT_ERROR("  - event: {event: stopped, fault: dead, within_s: 0.3}\n", "key 'expect[0].event.fault'",
               "only with event servo_fault");
}

TEST(ExpectationYaml, ControllerEventsNeedTheControllerDrive) {
  for (const char* ev : {"failsafe", "link_hold", "link_lost", "fall_detected", "servos_off", "active", "walking",
                         "not_walking", "imu_fault", "servo_fault"})
    EXPECT_ERROR("  - event: {event: " + std::string(ev) + ", within_s: 1}\n",
                 "exp.yaml:4: key 'expect[0].event.event'",
                 "reads the controller's state: the scenario needs the controller drive");
  for (const char* ev : {"fallen", "stopped", "standing"})
    EXPECT_EQ(error_of("  - event: {event: " + std::string(ev) + ", within_s: 1}\n"), "no error") << ev;
  EXPECT_EQ(error_of("  - event: {event: walking, within_s: 1}\n", kPadHead), "no error");
  EXPECT_ERROR("  - signal: {signal: cmd_vx_mps, stat: max, max: 1}\n", "key 'expect[0].signal.signal'",
               "needs the controller drive");
}

TEST(ExpectationYaml, LinkLossTriggerNeedsALinkLossWindow) {
  EXPECT_ERROR("  - event: {event: stopped, within_s: 1, after: link_loss}\n",
               "exp.yaml:4: key 'expect[0].event.after'", "'link_loss' needs a gamepad.link_loss window");
  // Windows are found at or after from_s: none starts after 6.5 s.
  EXPECT_PAD_ERROR("  - event: {event: failsafe, within_s: 1, after: link_loss, from_s: 6.5}\n",
                   "exp.yaml:10: key 'expect[0].event.after'", "starting at or after from_s (6.5 s)");
}

TEST(ExpectationYaml, Signals) {
  EXPECT_ERROR("  - signal: {signal: roll_rad, stat: max, max: 1}\n", "exp.yaml:4: key 'expect[0].signal.signal'",
               "unknown signal 'roll_rad' (known: x_m, y_m, z_m, height_m, roll_deg");
  EXPECT_ERROR("  - signal: {signal: roll_deg, stat: rms, max: 1}\n", "key 'expect[0].signal.stat'",
               "unknown stat 'rms' (known: max, min, mean, final)");
  EXPECT_ERROR("  - signal: {stat: max, max: 1}\n", "key 'expect[0].signal'", "needs signal (");
  EXPECT_ERROR("  - signal: {signal: z_m, max: 1}\n", "key 'expect[0].signal'", "needs stat (max, min, mean, final)");
  EXPECT_ERROR("  - signal: {signal: link_z_m, stat: max, max: 1}\n", "key 'expect[0].signal'", "needs link");
  EXPECT_ERROR("  - signal: {signal: z_m, link: FR_paw, stat: max, max: 1}\n", "key 'expect[0].signal.link'",
               "only the link_z_m signal takes a link");
}

TEST(ExpectationYaml, ActuatorKindsNeedTheActuatorModels) {
  const std::string head =
      std::string("model: {file: ") + HYPERDOG_MODEL + ", actuator_models: false}\nduration_s: 10\n";
  EXPECT_NE(error_of("  - max_servo_current: {max_A: 2}\n", head).find("exp.yaml:4: key 'expect[0].max_servo_current'"),
            std::string::npos);
  EXPECT_NE(error_of("  - max_paw_compression: {max_m: 0.01}\n", head).find("needs the paw spring models"),
            std::string::npos);
  EXPECT_EQ(error_of("  - max_tracking_error: {max_deg: 2}\n", head), "no error");
}

}  // namespace
}  // namespace hyperdog::sim
