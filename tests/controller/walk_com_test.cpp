// Walk gait: the centre of mass (model masses, independent FK) stays inside the support
// polygon of the stance paws whenever a leg swings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "test_driver.hpp"
#include "test_kinematics.hpp"

namespace hyperdog::controller {
namespace {

// Smallest signed distance of `c` to the edges of the convex polygon `poly` (xy): > 0 inside.
double support_margin_m(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& c) {
  double area2 = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  const double orient = area2 > 0 ? 1.0 : -1.0;
  double margin = 1e9;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d e = b - a, r = c - a;
    margin = std::min(margin, orient * (e.x() * r.y() - e.y() * r.x()) / e.norm());
  }
  return margin;
}

// Paws in the order FR, FL, BL, BR go round the body: a convex polygon when some are lifted.
constexpr std::array<int, kNumLegs> kRound = {kLegFR, kLegFL, kLegBL, kLegBR};

// Minimum COM margin over every swinging instant of `ms` of walking with stick inputs.
double min_walk_margin_m(const ControllerParams& p, float right_y, float right_x, bool rotation, int* swing_samples) {
  test::Driver d(p);
  const test::ModelMasses m = test::model_masses();
  d.pad.axes[kAxisRightY] = right_y;
  d.pad.axes[kAxisRightX] = right_x;
  d.tap(kButtonStart);
  if (rotation) d.tap(kButtonRightStick);
  d.tap(kButtonX);
  d.tap(kButtonBack);
  double margin = 1e9;
  *swing_samples = 0;
  for (int i = 0; i < 10000; ++i) {
    d.step_once();
    const ControllerOutput& o = d.out;
    if (std::none_of(o.in_swing.begin(), o.in_swing.end(), [](bool b) { return b; })) continue;
    std::vector<Eigen::Vector2d> poly;
    for (int leg : kRound) {
      if (o.in_swing[leg]) continue;
      const Eigen::Vector3d paw =
          test::paw_fk(p.leg[leg], std::array<double, 3>{o.joint_angle_rad[3 * leg], o.joint_angle_rad[3 * leg + 1],
                                                         o.joint_angle_rad[3 * leg + 2]});
      poly.push_back(paw.head<2>());
    }
    EXPECT_EQ(poly.size(), 3u);
    const Eigen::Vector3d com = test::center_of_mass(p, m, o.joint_angle_rad);
    margin = std::min(margin, support_margin_m(poly, com.head<2>()));
    ++*swing_samples;
  }
  return margin;
}

struct Case {
  float right_y, right_x;
  bool rotation;
};

TEST(WalkCom, CentreOfMassInsideSupportTriangleWhileSwinging) {
  const ControllerParams p = test::model_params();
  const std::array<Case, 12> cases = {Case{0.0f, 0.0f, false},  Case{0.4f, 0.0f, false},  Case{1.0f, 0.0f, false},
                                      Case{-0.4f, 0.0f, false}, Case{-1.0f, 0.0f, false}, Case{0.0f, 1.0f, false},
                                      Case{0.0f, -1.0f, false}, Case{0.0f, 0.3f, false},  Case{0.2f, 0.3f, true},
                                      Case{0.0f, 1.0f, true},   Case{0.0f, -1.0f, true},  Case{0.7f, 0.7f, false}};
  for (const Case& c : cases) {
    int samples = 0;
    const double margin = min_walk_margin_m(p, c.right_y, c.right_x, c.rotation, &samples);
    EXPECT_GT(samples, 3000);
    EXPECT_GT(margin, 0.005) << "stick y " << c.right_y << " x " << c.right_x << " rot " << c.rotation;
    std::printf("stick y %+.2f x %+.2f rot %d: min margin %.1f mm\n", c.right_y, c.right_x, c.rotation, margin * 1000);
  }
}

// The oracle bites: without the body lean the COM leaves the triangle.
TEST(WalkCom, WithoutLeanTheCentreOfMassLeaves) {
  ControllerParams p = test::model_params();
  p.gait.walk_lean_m = 0.0f;
  int samples = 0;
  EXPECT_LT(min_walk_margin_m(p, 0.0f, 0.0f, false, &samples), 0.0);
}

}  // namespace
}  // namespace hyperdog::controller
