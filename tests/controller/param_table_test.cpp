// The tunables' table (param_table.hpp): every field of the tuning structs reachable through
// exactly one entry, names and member paths consistent, defaults within the ranges, and each
// rule between fields tripping on a set that breaks it.

#include "hyperdog/controller/param_table.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

// The bytes of the parameter structs the table covers (all but geometry and limits).
struct TunableBytes {
  const void* at;
  size_t size;
  const char* what;
};

std::vector<TunableBytes> tunable_parts(const ControllerParams& p) {
  return {{&p.control_period_us, sizeof p.control_period_us, "control_period_us"},
          {&p.teleop, sizeof p.teleop, "teleop"},
          {&p.gait, sizeof p.gait, "gait"},
          {&p.planner, sizeof p.planner, "planner"},
          {&p.feedback, sizeof p.feedback, "feedback"},
          {&p.failsafe, sizeof p.failsafe, "failsafe"},
          {&p.velocity, sizeof p.velocity, "velocity"},
          {&p.faults, sizeof p.faults, "faults"},
          {&p.servo, sizeof p.servo, "servo"}};
}

// A non-zero value inside the entry's range.
double nonzero_in_range(const ParamDesc& d) {
  return d.max != 0.0 ? d.max : d.min;
}

TEST(ParamTable, EveryTunableFieldIsReachableFromTheTable) {
  // All-zero bytes, then every entry set to a non-zero value: no 4-byte word of a tuning
  // struct may stay zero (every field is 4 bytes but the bool, which shares its word with
  // padding), while geometry, limits and neutral points stay untouched.
  ControllerParams p;
  std::memset(static_cast<void*>(&p), 0, sizeof p);
  for (const ParamDesc& d : kParamTable) set_param_value(d, p, nonzero_in_range(d));
  for (const TunableBytes& part : tunable_parts(p)) {
    ASSERT_EQ(part.size % 4, 0u) << part.what;
    for (size_t w = 0; w < part.size / 4; ++w) {
      uint32_t word = 0;
      std::memcpy(&word, static_cast<const char*>(part.at) + 4 * w, 4);
      EXPECT_NE(word, 0u) << part.what << ": the field at byte " << 4 * w << " has no table entry";
    }
  }
  ControllerParams zero;
  std::memset(static_cast<void*>(&zero), 0, sizeof zero);
  EXPECT_EQ(std::memcmp(&p.leg, &zero.leg, sizeof p.leg), 0) << "geometry is model-only";
  EXPECT_EQ(std::memcmp(&p.joint_limit, &zero.joint_limit, sizeof p.joint_limit), 0) << "limits are model-only";
  EXPECT_EQ(p.neutral_x_front_m, 0.0f);
  EXPECT_EQ(p.neutral_x_back_m, 0.0f);
}

TEST(ParamTable, EachEntryReachesItsOwnFieldAlone) {
  // Setting one entry changes one field (one 4-byte word) and reads back exactly.
  const ControllerParams base = test::model_params();
  std::set<const void*> fields;
  for (const ParamDesc& d : kParamTable) {
    ControllerParams p = base;
    const double v = param_value(d, base) == d.max ? d.min : d.max;
    set_param_value(d, p, v);
    EXPECT_EQ(param_value(d, p), d.type == ParamType::kFloat ? static_cast<double>(static_cast<float>(v)) : v)
        << d.name;
    int changed = 0;
    const auto* a = reinterpret_cast<const unsigned char*>(&base);
    const auto* b = reinterpret_cast<const unsigned char*>(&p);
    for (size_t w = 0; w < sizeof p / 4; ++w) changed += std::memcmp(a + 4 * w, b + 4 * w, 4) != 0;
    EXPECT_EQ(changed, 1) << d.name;
    const void* field = d.as_bool     ? static_cast<void*>(d.as_bool(p))
                        : d.as_uint32 ? static_cast<void*>(d.as_uint32(p))
                                      : static_cast<void*>(d.as_float(p));
    const auto offset = static_cast<const unsigned char*>(field) - reinterpret_cast<unsigned char*>(&p);
    EXPECT_TRUE(fields.insert(reinterpret_cast<const void*>(offset)).second) << d.name << ": a field given twice";
  }
  EXPECT_EQ(fields.size(), static_cast<size_t>(kNumParams));
}

TEST(ParamTable, NamesAreUniqueGroupedAndMatchTheLayout) {
  std::set<std::string> names, closed_groups;
  std::string group;
  for (int i = 0; i < kNumParams; ++i) {
    const ParamDesc& d = kParamTable[i];
    EXPECT_TRUE(names.insert(d.name).second) << d.name;
    EXPECT_EQ(find_param(d.name), &d);
    // Exactly one accessor, the one of the type.
    EXPECT_EQ((d.as_bool != nullptr) + (d.as_uint32 != nullptr) + (d.as_float != nullptr), 1) << d.name;
    EXPECT_EQ(d.as_bool != nullptr, d.type == ParamType::kBool) << d.name;
    EXPECT_EQ(d.as_uint32 != nullptr, d.type == ParamType::kUint32) << d.name;
    EXPECT_LT(d.min, d.max) << d.name;
    EXPECT_GT(std::strlen(d.description), 5u) << d.name;
    // Contiguous groups: a group never comes back after another one.
    const std::string name = d.name;
    const std::string g = name.find('.') == std::string::npos ? "" : name.substr(0, name.find('.'));
    if (g != group) {
      EXPECT_TRUE(closed_groups.insert(group).second || group.empty()) << group;
      EXPECT_EQ(closed_groups.count(g), 0u) << d.name << ": group '" << g << "' split";
      group = g;
    }
    if (g != "servo") {
      EXPECT_EQ(name, d.member) << "outside servo, the key is the member path";
    }
  }
  EXPECT_EQ(find_param("gait.no_such_key"), nullptr);
  // Servo entries: channel c = 3 * leg + k is LEG_JOINT, six fields in the documented order.
  const char* fields[6] = {"center_us", "us_per_rad", "center_rad", "direction", "min_us", "max_us"};
  for (int c = 0; c < kNumJoints; ++c)
    for (int f = 0; f < 6; ++f) {
      const ParamDesc& d = kParamTable[kServoParamBase + 6 * c + f];
      const std::string key = std::string(kLegNames[c / 3]) + "_" + kJointNames[c % 3];
      EXPECT_EQ(std::string(d.name), "servo." + key + "." + fields[f]);
      EXPECT_EQ(std::string(d.member), "servo[" + std::to_string(c) + "]." + fields[f]);
    }
  EXPECT_NE(find_param("servo.FR_knee.center_us"), nullptr);
  EXPECT_NE(find_param("gait.trot_cycle_us"), nullptr);
  EXPECT_NE(find_param("feedback.attitude_gain_per_s"), nullptr);
  EXPECT_NE(find_param("failsafe.link_lost_us"), nullptr);
}

TEST(ParamTable, DefaultsAreWithinTheRangesAndTheRules) {
  // The compiled defaults (servo calibration has none: the model gives it) and the model's set.
  const ControllerParams compiled{};
  for (int i = 0; i < kServoParamBase; ++i)
    EXPECT_TRUE(param_in_range(kParamTable[i], param_value(kParamTable[i], compiled))) << kParamTable[i].name;
  const ControllerParams model = test::model_params();
  for (const ParamDesc& d : kParamTable) EXPECT_TRUE(param_in_range(d, param_value(d, model))) << d.name;
  ParamConflict c[4];
  EXPECT_EQ(check_param_relations(test::model_params(), c, 4), 0);
}

TEST(ParamTable, RangesCompareFloatsInFloat) {
  const ParamDesc& d = *find_param("teleop.max_slant_y_m");  // [0, 0.3]
  EXPECT_TRUE(param_in_range(d, static_cast<double>(0.3f)));
  EXPECT_FALSE(param_in_range(d, 0.31));
  EXPECT_FALSE(param_in_range(d, -0.01));
  const ParamDesc& u = *find_param("gait.trot_cycle_us");  // [100000, 10000000]
  EXPECT_TRUE(param_in_range(u, 100000));
  EXPECT_FALSE(param_in_range(u, 99999));
}

// Each rule between fields: broken by one change, naming both keys.
TEST(ParamTable, EveryRuleBetweenFieldsTrips) {
  struct Case {
    const char* key;
    double value;
    const char* expect_key;
    const char* expect_other;  // null: a rule on the key alone
  };
  const Case cases[] = {
      {"gait.trot_swing_us", 400001, "gait.trot_swing_us", "gait.trot_cycle_us"},
      {"gait.short_trot_cycle_us", 300000, "gait.short_trot_swing_us", "gait.short_trot_cycle_us"},
      {"gait.walk_swing_us", 375001, "gait.walk_swing_us", "gait.walk_base_cycle_us"},
      {"teleop.height_max_m", 0.09, "teleop.height_min_m", "teleop.height_max_m"},
      {"teleop.height_min_m", 0.25, "teleop.height_min_m", "teleop.height_max_m"},
      {"teleop.default_height_m", 0.26, "teleop.default_height_m", "teleop.height_max_m"},
      {"teleop.swing_height_min_m", 0.06, "teleop.default_swing_height_m", "teleop.swing_height_min_m"},
      {"failsafe.link_lost_height_m", 0.08, "failsafe.link_lost_height_m", "teleop.height_min_m"},
      {"failsafe.link_hold_us", 2000000, "failsafe.link_hold_us", "failsafe.link_lost_us"},
      {"feedback.contact_off_score", 1.0, "feedback.contact_off_score", "feedback.contact_on_score"},
      {"gait.climb_off_slope_rad", 0.3, "gait.climb_off_slope_rad", "gait.climb_on_slope_rad"},
      {"gait.trot_matching_off_stride_m", 0.15, "gait.trot_matching_off_stride_m", "gait.trot_matching_on_stride_m"},
      {"servo.BL_knee.direction", 0.5, "servo.BL_knee.direction", nullptr},
      {"servo.FR_hip.min_us", 2500, "servo.FR_hip.min_us", "servo.FR_hip.max_us"},
      {"servo.FL_upper.center_us", 2600, "servo.FL_upper.center_us", "servo.FL_upper.max_us"},
      {"servo.FL_upper.center_us", 400, "servo.FL_upper.center_us", "servo.FL_upper.min_us"},
  };
  for (const Case& k : cases) {
    ControllerParams p = test::model_params();
    const ParamDesc* d = find_param(k.key);
    ASSERT_NE(d, nullptr) << k.key;
    ASSERT_TRUE(param_in_range(*d, k.value)) << k.key << ": the case must pass the single range";
    set_param_value(*d, p, k.value);
    ParamConflict c[4];
    ASSERT_GE(check_param_relations(p, c, 4), 1) << k.key;
    EXPECT_STREQ(c[0].key->name, k.expect_key) << k.key;
    if (k.expect_other) {
      EXPECT_STREQ(c[0].other ? c[0].other->name : "", k.expect_other) << k.key;
    } else {
      EXPECT_EQ(c[0].other, nullptr) << k.key;
    }
  }
  // The count goes on past the capacity.
  ControllerParams p = test::model_params();
  for (int ch = 0; ch < kNumJoints; ++ch) p.servo[ch].direction = 0.0f;
  ParamConflict c[2];
  EXPECT_EQ(check_param_relations(p, c, 2), kNumJoints);
}

}  // namespace
}  // namespace hyperdog::controller
