// The controller's tunables, one descriptor each: dotted name, type, unit, range, one-line
// description and access to the field of ControllerParams. The one list the parameter files,
// the dump, the hash and the firmware's generated header are made from. Geometry, joint
// limits and neutral points are not in it (the model file is their only source).
#pragma once

#include <cstdint>

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

enum class ParamType : uint8_t { kBool, kUint32, kFloat };

/// One tunable. Exactly one of as_bool, as_uint32, as_float is set (the one of `type`).
struct ParamDesc {
  const char* name;    // dotted key in a parameter file: "gait.trot_cycle_us", "servo.FR_knee.min_us"
  const char* member;  // C++ path of the field in ControllerParams: "gait.trot_cycle_us", "servo[2].min_us"
  ParamType type;      // bool, uint32 or float
  const char* unit;    // "us", "m", "rad", "m/s", ... ("" for a plain number)
  double min;          // closed range [min, max] (bool: 0, 1)
  double max;
  const char* description;  // one line
  bool* (*as_bool)(ControllerParams&);
  uint32_t* (*as_uint32)(ControllerParams&);
  float* (*as_float)(ControllerParams&);
};

/// Tunables: control period 1, teleop 18, gait 19 + touchdown 6 + trot shift 1 + swing ease 1 + frame hold 1
/// + climbing touchdowns 3 + swings 2 + contact and compliance 2 + descending touchdowns 3 + classic-trot touchdowns 5
/// + trotting in place 5 + walk touchdowns 2 + short-swing-trot touchdowns 2,
/// planner 3 + compliance 4, feedback 19 + ground-following hand-over 2, IMU check 13, failsafe 5 + lowered-pose tilt
/// filter 1, velocity loop 15 + walk and reach 2 + slope yield 2 + held samples 1 + sideways roll 1, roll foot
/// placement 5, yaw hold 8, servo faults 19, servo calibration 6 per channel.
inline constexpr int kNumParams = 1 + 18 + 19 + 6 + 1 + 1 + 1 + 3 + 2 + 2 + 3 + 5 + 5 + 2 + 2 + 3 + 4 + 19 + 2 + 13 +
                                  5 + 1 + 15 + 2 + 2 + 1 + 1 + 5 + 8 + 19 + 6 * kNumJoints;
/// Index of servo channel 0's first entry; channel c's six follow at kServoParamBase + 6 c:
/// center_us, us_per_rad, center_rad, direction, min_us, max_us.
inline constexpr int kServoParamBase = kNumParams - 6 * kNumJoints;
/// Joint names within a leg, k = 0, 1, 2 (channel 3 * leg + k): servo keys are LEG_JOINT.
inline constexpr const char* kJointNames[kJointsPerLeg] = {"hip", "upper", "knee"};

/// The table, grouped by the first part of the name (a group's entries are contiguous).
extern const ParamDesc kParamTable[kNumParams];

/// The entry named `name`, or null.
const ParamDesc* find_param(const char* name);

/// The field's value (bool: 0 or 1; uint32 and float exactly).
double param_value(const ParamDesc& d, const ControllerParams& p);
/// Sets the field (bool: v != 0; uint32: truncated; float: rounded to nearest). No range check.
void set_param_value(const ParamDesc& d, ControllerParams& p, double v);
/// v within [min, max] (float entries compare in float, so a bound like 0.1 admits 0.1f).
bool param_in_range(const ParamDesc& d, double v);

/// A rule between tunables that a set breaks: `key` must relate to `other` as `rule` says,
/// e.g. {"gait.trot_swing_us", "must be at most half of", "gait.trot_cycle_us"}.
struct ParamConflict {
  const ParamDesc* key;
  const char* rule;
  const ParamDesc* other;  // null for a rule on `key` alone ("must be -1 or +1")
};

/// The rules between fields that the single ranges cannot state (swing within its cycle,
/// min below max, ...). Writes up to `max` broken rules to `out`; returns how many there are.
int check_param_relations(const ControllerParams& p, ParamConflict* out, int max);

}  // namespace hyperdog::controller
