// Tests of sim/model/twin_spec: a valid fixture parses into the expected values; each
// malformed variant fails with an error naming the file, the line and the element.

#include "sim/model/twin_spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace hyperdog::sim {
namespace {

// A complete <twin> (models/README.md schema). Paws are listed out of leg order on purpose.
constexpr char kUrdf[] = R"(<?xml version="1.0"?>
<robot name="fixture">
  <link name="base_link"/>
  <twin version="1">
    <servo_type name="RDS5160"
        stall_torque_Nm="7.0" no_load_speed_s_per_60deg="0.15" nominal_voltage_V="8.4"
        idle_current_A="0.15" current_limit_A="2.5" current_limit_enabled="false"
        deadband_deg="0.3" full_drive_error_deg="4.0" gear_friction_Nm="0.05"
        pot_resolution_deg="0.25" mass_kg="0.150" source="paper III-B"/>
    <pwm chip="PCA9685" oscillator_Hz="25000000" frequency_Hz="50" resolution_counts="4096"/>
    <servo joint="FR_hip_joint" type="RDS5160" channel="0" center_us="1500" us_per_deg="7.4074" center_deg="0" direction="1" min_us="500" max_us="2500"/>
    <servo joint="FR_upper_joint" type="RDS5160" channel="1" center_us="1500" us_per_deg="7.4074" center_deg="50" direction="1" min_us="500" max_us="2500"/>
    <servo joint="FR_lower_joint" type="RDS5160" channel="2" linkage="knee" upper_joint="FR_upper_joint" center_us="1500" us_per_deg="7.4074" center_deg="90" direction="-1" min_us="500" max_us="2500"/>
    <servo joint="FL_hip_joint" type="RDS5160" channel="3" center_us="1500" us_per_deg="7.4074" center_deg="0" direction="1" min_us="500" max_us="2500"/>
    <servo joint="FL_upper_joint" type="RDS5160" channel="4" center_us="1500" us_per_deg="7.4074" center_deg="50" direction="1" min_us="500" max_us="2500"/>
    <servo joint="FL_lower_joint" type="RDS5160" channel="5" linkage="knee" upper_joint="FL_upper_joint" center_us="1500" us_per_deg="7.4074" center_deg="90" direction="1" min_us="500" max_us="2500"/>
    <servo joint="BL_hip_joint" type="RDS5160" channel="9" center_us="1500" us_per_deg="7.4074" center_deg="0" direction="1" min_us="500" max_us="2500"/>
    <servo joint="BL_upper_joint" type="RDS5160" channel="10" center_us="1500" us_per_deg="7.4074" center_deg="50" direction="1" min_us="500" max_us="2500"/>
    <servo joint="BL_lower_joint" type="RDS5160" channel="11" linkage="knee" upper_joint="BL_upper_joint" center_us="1500" us_per_deg="7.4074" center_deg="90" direction="1" min_us="500" max_us="2500"/>
    <servo joint="BR_hip_joint" type="RDS5160" channel="6" center_us="1500" us_per_deg="7.4074" center_deg="0" direction="1" min_us="500" max_us="2500"/>
    <servo joint="BR_upper_joint" type="RDS5160" channel="7" center_us="1500" us_per_deg="7.4074" center_deg="50" direction="1" min_us="500" max_us="2500"/>
    <servo joint="BR_lower_joint" type="RDS5160" channel="8" linkage="knee" upper_joint="BR_upper_joint" center_us="1500" us_per_deg="7.4074" center_deg="90" direction="1" min_us="500" max_us="2500"/>
    <paw joint="BL_paw_joint" preload_N="148" stiffness_N_per_m="10000" travel_m="0.010" damping_Ns_per_m="30" stop_stiffness_N_per_m="2000000"/>
    <paw joint="FR_paw_joint" preload_N="148" stiffness_N_per_m="10000" travel_m="0.010" damping_Ns_per_m="30" stop_stiffness_N_per_m="2000000"/>
    <paw joint="FL_paw_joint" preload_N="148" stiffness_N_per_m="10000" travel_m="0.010" damping_Ns_per_m="30" stop_stiffness_N_per_m="2000000"/>
    <paw joint="BR_paw_joint" preload_N="148" stiffness_N_per_m="10000" travel_m="0.010" damping_Ns_per_m="30" stop_stiffness_N_per_m="2000000"/>
    <battery capacity_Ah="8.8" full_V="8.4" empty_V="6.4" internal_resistance_ohm="0.06" initial_soc="1.0" cutoff_V="6.4"/>
    <electronics computer_W="5.0" mcu_W="0.4" peripherals_W="0.2" regulator_efficiency="0.87"/>
    <imu link="base_link" rate_Hz="500" accel_noise_mps2="0.02" gyro_noise_radps="0.002" orientation_noise_rad="0.002"/>
    <current_sensor range_A="10" adc_bits="12" noise_A="0.02"/>
    <leg name="FR" hip_joint="FR_hip_joint" upper_joint="FR_upper_joint" lower_joint="FR_lower_joint" paw_joint="FR_paw_joint" paw_link="FR_paw_link"/>
    <leg name="FL" hip_joint="FL_hip_joint" upper_joint="FL_upper_joint" lower_joint="FL_lower_joint" paw_joint="FL_paw_joint" paw_link="FL_paw_link"/>
    <leg name="BR" hip_joint="BR_hip_joint" upper_joint="BR_upper_joint" lower_joint="BR_lower_joint" paw_joint="BR_paw_joint" paw_link="BR_paw_link"/>
    <leg name="BL" hip_joint="BL_hip_joint" upper_joint="BL_upper_joint" lower_joint="BL_lower_joint" paw_joint="BL_paw_joint" paw_link="BL_paw_link"/>
    <gait neutral_x_front_m="-0.010" neutral_x_back_m="-0.070"/>
  </twin>
</robot>
)";

constexpr char kFile[] = "fixture.urdf";

// 1-based line of the first occurrence of `needle` in the fixture.
int line_of(const std::string& xml, const std::string& needle) {
  const size_t at = xml.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(at), '\n'));
}

// The fixture with the first `from` replaced by `to` (which must exist).
std::string with(const std::string& from, const std::string& to, std::string xml = kUrdf) {
  const size_t at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return xml.replace(at, from.size(), to);
}

// Parses `xml` expecting a ModelError; returns what().
std::string error_of(const std::string& xml) {
  try {
    parse_twin_spec_string(xml, kFile);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ModelError";
  return {};
}

std::string prefix(int line, const std::string& element) {
  return std::string(kFile) + ":" + std::to_string(line) + ": element " + element + ": ";
}

TEST(TwinSpec, ValidFixtureParses) {
  const TwinSpec spec = parse_twin_spec_string(kUrdf, kFile);
  EXPECT_EQ(spec.version, 1);
  ASSERT_EQ(spec.servo_types.size(), 1u);
  const ServoTypeSpec& t = spec.servo_types[0];
  EXPECT_EQ(t.name, "RDS5160");
  EXPECT_DOUBLE_EQ(t.stall_torque_Nm, 7.0);
  EXPECT_DOUBLE_EQ(t.no_load_speed_s_per_60deg, 0.15);
  EXPECT_FALSE(t.current_limit_enabled);
  EXPECT_DOUBLE_EQ(t.current_limit_A, 2.5);
  EXPECT_DOUBLE_EQ(t.pot_noise_deg, 0.0);  // optional, absent
  EXPECT_EQ(spec.pwm.resolution_counts, 4096);
  EXPECT_DOUBLE_EQ(spec.pwm.oscillator_Hz, 25e6);

  // Servos sorted by channel, knee linkage on k = 2
  ASSERT_EQ(spec.servos.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(spec.servos[i].channel, i);
  EXPECT_EQ(spec.servos[6].joint, "BR_hip_joint");
  const ServoSpec& fr_knee = spec.servos[2];
  EXPECT_EQ(fr_knee.linkage, Linkage::kKnee);
  EXPECT_EQ(fr_knee.upper_joint, "FR_upper_joint");
  EXPECT_EQ(fr_knee.direction, -1);
  EXPECT_DOUBLE_EQ(fr_knee.center_deg, 90.0);
  EXPECT_EQ(spec.servos[0].linkage, Linkage::kDirect);
  EXPECT_EQ(&spec.type_of(fr_knee), &spec.servo_types[0]);
  EXPECT_EQ(spec.find_servo("BL_upper_joint"), 10);
  EXPECT_EQ(spec.find_servo("nope"), -1);
  EXPECT_EQ(spec.servos[0].source.line, line_of(kUrdf, "<servo joint=\"FR_hip_joint\""));

  // Paws reordered into leg order
  ASSERT_EQ(spec.paws.size(), 4u);
  EXPECT_EQ(spec.paws[0].joint, "FR_paw_joint");
  EXPECT_EQ(spec.paws[3].joint, "BL_paw_joint");
  EXPECT_DOUBLE_EQ(spec.paws[1].preload_N, 148.0);
  EXPECT_DOUBLE_EQ(spec.paws[1].stop_stiffness_N_per_m, 2e6);

  EXPECT_DOUBLE_EQ(spec.battery.capacity_Ah, 8.8);
  EXPECT_DOUBLE_EQ(spec.battery.internal_resistance_ohm, 0.06);
  EXPECT_DOUBLE_EQ(spec.battery.cutoff_V, 6.4);
  EXPECT_DOUBLE_EQ(spec.electronics.computer_W, 5.0);
  EXPECT_DOUBLE_EQ(spec.electronics.mcu_W, 0.4);
  EXPECT_DOUBLE_EQ(spec.electronics.peripherals_W, 0.2);
  EXPECT_DOUBLE_EQ(spec.electronics.regulator_efficiency, 0.87);
  EXPECT_EQ(spec.imu.link, "base_link");
  EXPECT_DOUBLE_EQ(spec.imu.rate_Hz, 500.0);
  EXPECT_EQ(spec.current_sensor.adc_bits, 12);
  ASSERT_EQ(spec.legs.size(), 4u);
  EXPECT_EQ(spec.legs[2].name, "BR");
  EXPECT_EQ(spec.legs[2].paw_link, "BR_paw_link");
  EXPECT_DOUBLE_EQ(spec.gait.neutral_x_back_m, -0.070);
}

TEST(TwinSpec, OptionalPotNoiseIsRead) {
  const TwinSpec spec =
      parse_twin_spec_string(with("mass_kg=\"0.150\"", "mass_kg=\"0.150\" pot_noise_deg=\"0.1\""), kFile);
  EXPECT_DOUBLE_EQ(spec.servo_types[0].pot_noise_deg, 0.1);
}

TEST(TwinSpec, MissingAttributeNamesFileLineElement) {
  const std::string xml = with(" us_per_deg=\"7.4074\" center_deg=\"0\"", " center_deg=\"0\"");
  const int line = line_of(xml, "<servo joint=\"FR_hip_joint\"");
  EXPECT_EQ(error_of(xml), prefix(line, "<servo joint=\"FR_hip_joint\">") + "attribute 'us_per_deg' is missing");
}

TEST(TwinSpec, NanIsRejected) {
  const std::string xml = with("stiffness_N_per_m=\"10000\"", "stiffness_N_per_m=\"nan\"");
  const int line = line_of(xml, "<paw joint=\"BL_paw_joint\"");
  EXPECT_EQ(error_of(xml), prefix(line, "<paw joint=\"BL_paw_joint\">") +
                               "attribute 'stiffness_N_per_m' = \"nan\" is not a finite number");
}

TEST(TwinSpec, NonNumericIsRejected) {
  const std::string xml = with("capacity_Ah=\"8.8\"", "capacity_Ah=\"8.8Ah\"");
  EXPECT_EQ(error_of(xml),
            prefix(line_of(xml, "<battery"), "<battery>") + "attribute 'capacity_Ah' = \"8.8Ah\" is not a number");
}

TEST(TwinSpec, NegativeStiffnessIsRejected) {
  const std::string xml = with("stiffness_N_per_m=\"10000\"", "stiffness_N_per_m=\"-10000\"");
  EXPECT_EQ(error_of(xml), prefix(line_of(xml, "<paw joint=\"BL_paw_joint\""), "<paw joint=\"BL_paw_joint\">") +
                               "attribute 'stiffness_N_per_m' = \"-10000\" must be > 0");
}

TEST(TwinSpec, DuplicateChannelIsRejected) {
  const std::string xml = with("joint=\"FL_hip_joint\" type=\"RDS5160\" channel=\"3\"",
                               "joint=\"FL_hip_joint\" type=\"RDS5160\" channel=\"0\"");
  const std::string error = error_of(xml);
  EXPECT_EQ(
      error.find(prefix(line_of(xml, "<servo joint=\"FL_hip_joint\""), "<servo joint=\"FL_hip_joint\">") +
                 "duplicate channel 0 (also on line " + std::to_string(line_of(xml, "<servo joint=\"FR_hip_joint\""))),
      0u)
      << error;
}

TEST(TwinSpec, UnknownServoTypeIsRejected) {
  const std::string xml = with("joint=\"BR_upper_joint\" type=\"RDS5160\"", "joint=\"BR_upper_joint\" type=\"MG996R\"");
  EXPECT_EQ(error_of(xml), prefix(line_of(xml, "<servo joint=\"BR_upper_joint\""), "<servo joint=\"BR_upper_joint\">") +
                               "attribute 'type' = \"MG996R\": unknown servo type");
}

TEST(TwinSpec, MissingElementIsRejected) {
  std::string xml = kUrdf;
  const size_t begin = xml.find("<battery ");
  xml.replace(begin, xml.find("/>", begin) + 2 - begin, "<!-- no battery -->");
  EXPECT_EQ(error_of(xml), prefix(line_of(xml, "<twin"), "<twin>") + "missing required child <battery>");
}

TEST(TwinSpec, UnknownElementIsRejected) {
  const std::string xml = with("<battery ", "<batery ");
  EXPECT_EQ(error_of(xml), prefix(line_of(xml, "<batery"), "<batery>") + "unknown element in <twin>");
}

TEST(TwinSpec, UnknownAttributeIsRejected) {
  const std::string xml = with("adc_bits=\"12\"", "adc_bits=\"12\" colour=\"red\"");
  EXPECT_EQ(error_of(xml), prefix(line_of(xml, "<current_sensor"), "<current_sensor>") + "unknown attribute 'colour'");
}

TEST(TwinSpec, OutOfRangeAndInconsistentValuesAreRejected) {
  EXPECT_NE(
      error_of(with("initial_soc=\"1.0\"", "initial_soc=\"1.5\"")).find("'initial_soc' = \"1.5\" must be in [0, 1]"),
      std::string::npos);
  EXPECT_NE(error_of(with("full_drive_error_deg=\"4.0\"", "full_drive_error_deg=\"0.2\"")).find("must be > 0.3"),
            std::string::npos);
  EXPECT_NE(error_of(with("direction=\"-1\"", "direction=\"0\"")).find("'direction' = \"0\" must be 1 or -1"),
            std::string::npos);
  EXPECT_NE(error_of(with("channel=\"11\"", "channel=\"16\"")).find("'channel' = \"16\" must be in [0, 15]"),
            std::string::npos);
  EXPECT_NE(error_of(with("current_limit_enabled=\"false\"", "current_limit_enabled=\"no\""))
                .find("must be \"true\" or \"false\""),
            std::string::npos);
  EXPECT_NE(error_of(with("frequency_Hz=\"50\"", "frequency_Hz=\"5000\"")).find("outside the PCA9685's [3, 255]"),
            std::string::npos);
}

TEST(TwinSpec, BadElectronicsAndCutoffValuesNameTheAttribute) {
  const std::string file_line = std::string(kFile) + ":" + std::to_string(line_of(kUrdf, "<electronics")) + ": ";
  const auto electronics_error = [&](const std::string& from, const std::string& to) {
    const std::string xml = with(from, to);
    const std::string e = error_of(xml);
    EXPECT_EQ(e.find(file_line + "element <electronics>: "), 0u) << e;
    return e;
  };
  EXPECT_NE(
      electronics_error("computer_W=\"5.0\"", "computer_W=\"-5\"").find("attribute 'computer_W' = \"-5\" must be >= 0"),
      std::string::npos);
  EXPECT_NE(electronics_error("mcu_W=\"0.4\"", "mcu_W=\"0.4W\"").find("attribute 'mcu_W' = \"0.4W\" is not a number"),
            std::string::npos);
  EXPECT_NE(electronics_error("peripherals_W=\"0.2\"", "peripherals_W=\"inf\"")
                .find("attribute 'peripherals_W' = \"inf\" is not a finite number"),
            std::string::npos);
  EXPECT_NE(electronics_error("regulator_efficiency=\"0.87\"", "regulator_efficiency=\"1.2\"")
                .find("attribute 'regulator_efficiency' = \"1.2\" must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(electronics_error("regulator_efficiency=\"0.87\"", "regulator_efficiency=\"0\"")
                .find("attribute 'regulator_efficiency' = \"0\" must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(electronics_error(" mcu_W=\"0.4\"", "").find("attribute 'mcu_W' is missing"), std::string::npos);
  // The cut-off lies between 0 and the full voltage.
  EXPECT_NE(
      error_of(with("cutoff_V=\"6.4\"", "cutoff_V=\"9\"")).find("attribute 'cutoff_V' = \"9\" must be in (0, 8.4)"),
      std::string::npos);
  // The element is required.
  std::string xml = kUrdf;
  const size_t begin = xml.find("<electronics ");
  xml.replace(begin, xml.find("/>", begin) + 2 - begin, "<!-- none -->");
  EXPECT_EQ(error_of(xml), prefix(line_of(xml, "<twin"), "<twin>") + "missing required child <electronics>");
}

TEST(TwinSpec, LegLayoutIsChecked) {
  // Knee servo without its linkage
  const std::string no_linkage = with("linkage=\"knee\" upper_joint=\"FL_upper_joint\" ", "");
  EXPECT_EQ(error_of(no_linkage),
            prefix(line_of(no_linkage, "<servo joint=\"FL_lower_joint\""), "<servo joint=\"FL_lower_joint\">") +
                "the knee servo needs linkage=\"knee\" upper_joint=\"FL_upper_joint\"");
  // Channels must follow 3 * leg + k
  const std::string swapped = with("joint=\"BL_hip_joint\" type=\"RDS5160\" channel=\"9\"",
                                   "joint=\"BL_hip_joint\" type=\"RDS5160\" channel=\"12\"");
  EXPECT_NE(error_of(swapped).find("attribute 'channel' = \"12\" must be 9 (3 * leg + k)"), std::string::npos);
  // Leg order FR, FL, BR, BL
  const std::string renamed = with("<leg name=\"FL\"", "<leg name=\"LF\"");
  EXPECT_NE(error_of(renamed).find("element <leg name=\"LF\">: leg 1 must be named \"FL\""), std::string::npos);
}

TEST(TwinSpec, XmlSyntaxErrorNamesTheLine) {
  const std::string xml = with("<gait neutral_x_front_m=\"-0.010\"", "<gait neutral_x_front_m=-0.010");
  const std::string error = error_of(xml);
  EXPECT_EQ(error.find(std::string(kFile) + ":" + std::to_string(line_of(xml, "<gait"))), 0u) << error;
}

TEST(TwinSpec, MissingFileIsAModelError) {
  EXPECT_THROW(parse_twin_spec_file("/nonexistent/hyperdog.urdf"), ModelError);
}

// The real model file, models/hyperdog.urdf.
TEST(TwinSpec, RealModelFileParses) {
  ASSERT_TRUE(std::filesystem::exists(HYPERDOG_MODEL)) << "no " << HYPERDOG_MODEL;
  const TwinSpec spec = parse_twin_spec_file(HYPERDOG_MODEL);
  EXPECT_EQ(spec.servos.size(), 12u);
  EXPECT_EQ(spec.paws.size(), 4u);
  EXPECT_EQ(spec.servos[2].linkage, Linkage::kKnee);
  EXPECT_EQ(spec.servos[2].upper_joint, "FR_upper_joint");
  EXPECT_DOUBLE_EQ(spec.type_of(spec.servos[0]).stall_torque_Nm, 7.0);
}

}  // namespace
}  // namespace hyperdog::sim
