// Tests of sim/sensors/servo_feedback: quantization steps, ADC range, noise statistics.

#include "sim/sensors/servo_feedback.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/model/twin_spec.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kSamples = 100000;

CurrentSensorParams paper_current_sensor(double noise_A) {
  CurrentSensorSpec spec;
  spec.range_A = 10;
  spec.adc_bits = 12;
  spec.noise_A = noise_A;
  return current_sensor_params_from(spec);
}

PotParams pot(double resolution_deg, double noise_deg) {
  ServoTypeSpec spec;
  spec.pot_resolution_deg = resolution_deg;
  spec.pot_noise_deg = noise_deg;
  return pot_params_from(spec);
}

// Is x an integer multiple of step?
bool on_grid(double x, double step) {
  return std::abs(x / step - std::round(x / step)) < 1e-9;
}

TEST(Pot, QuantizesToTheResolution) {
  const PotParams p = pot(0.25, 0.0);
  SensorNoiseState s = pot_initial_state(1, 0);
  EXPECT_NEAR(pot_read(p, s, 10.1 * kDeg), 10.0 * kDeg, 1e-12);
  EXPECT_NEAR(pot_read(p, s, 10.13 * kDeg), 10.25 * kDeg, 1e-12);
  EXPECT_NEAR(pot_read(p, s, -0.12 * kDeg), 0.0, 1e-12);
}

// Noise before quantization dithers: the mean tracks the true angle, the variance is the
// noise's plus the quantizer's step^2 / 12.
TEST(Pot, NoisyReadingsAreOnTheGridWithTheExpectedStatistics) {
  const PotParams p = pot(0.25, 0.5);
  SensorNoiseState s = pot_initial_state(9, 4);
  const double truth = 20.07 * kDeg;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = pot_read(p, s, truth);
    ASSERT_TRUE(on_grid(x, p.resolution_rad));
    sum += x - truth;
    sum_sq += (x - truth) * (x - truth);
  }
  const double sigma = std::sqrt(std::pow(0.5 * kDeg, 2) + std::pow(0.25 * kDeg, 2) / 12.0);
  EXPECT_NEAR(sum / kSamples, 0.0, 4 * sigma / std::sqrt(kSamples));
  EXPECT_NEAR(std::sqrt(sum_sq / kSamples), sigma, 0.02 * sigma);
}

TEST(CurrentSensor, OneCountIsRangeOver2048) {
  const CurrentSensorParams p = paper_current_sensor(0.0);
  EXPECT_NEAR(p.lsb_A, 20.0 / 4096, 1e-15);  // 4.883 mA
  SensorNoiseState s = current_sensor_initial_state(1, 3);
  EXPECT_NEAR(current_sensor_read(p, s, 1.0), std::round(1.0 / p.lsb_A) * p.lsb_A, 1e-15);
  EXPECT_NEAR(current_sensor_read(p, s, 0.0024), 0.0, 1e-15);
  EXPECT_NEAR(current_sensor_read(p, s, 0.0025), p.lsb_A, 1e-15);
  // Full scale: codes -2048 .. 2047
  EXPECT_NEAR(current_sensor_read(p, s, 50.0), 2047 * p.lsb_A, 1e-12);
  EXPECT_NEAR(current_sensor_read(p, s, -50.0), -10.0, 1e-12);
}

TEST(CurrentSensor, NoiseStatisticsOverManySamples) {
  const CurrentSensorParams p = paper_current_sensor(0.02);
  SensorNoiseState s = current_sensor_initial_state(5, 7);
  const double truth = 1.2345;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = current_sensor_read(p, s, truth);
    ASSERT_TRUE(on_grid(x, p.lsb_A));
    sum += x - truth;
    sum_sq += (x - truth) * (x - truth);
  }
  const double sigma = std::sqrt(0.02 * 0.02 + p.lsb_A * p.lsb_A / 12.0);
  EXPECT_NEAR(sum / kSamples, 0.0, 4 * sigma / std::sqrt(kSamples));
  EXPECT_NEAR(std::sqrt(sum_sq / kSamples), sigma, 0.02 * sigma);
}

TEST(ServoFeedback, ChannelsHaveTheirOwnStreams) {
  const CurrentSensorParams p = paper_current_sensor(0.02);
  SensorNoiseState a = current_sensor_initial_state(11, 0);
  SensorNoiseState a_again = current_sensor_initial_state(11, 0);
  SensorNoiseState b = current_sensor_initial_state(11, 1);
  SensorNoiseState pot0 = pot_initial_state(11, 0);
  int same_as_b = 0;
  for (int i = 0; i < 200; ++i) {
    const double x = current_sensor_read(p, a, 1.0);
    ASSERT_EQ(x, current_sensor_read(p, a_again, 1.0));
    same_as_b += x == current_sensor_read(p, b, 1.0);
  }
  // Independent: readings coincide only by chance, P = 1 / (sqrt(2 pi) * 5.8 counts) = 7 %, ~14 of 200
  EXPECT_LT(same_as_b, 35);
  EXPECT_NE(rng_next_u64(pot0.rng), rng_next_u64(a.rng));
}

}  // namespace
}  // namespace hyperdog::sim
