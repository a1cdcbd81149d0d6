#pragma once
// What a scenario expects of its run (scenarios/README.md, "expect"): each expectation is a
// metric computed over the run (or a time window of it) and a bound it must meet.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace hyperdog::sim {

struct Expectation {
  std::string kind;            // e.g. "no_fall", "distance", "heading_change", "height", "max_tilt", ...
  std::string name;            // unique in the scenario; defaults to kind (+ index when repeated)
  double from_s = 0.0;         // time window the metric covers
  double to_s = -1.0;          // -1: the end of the run
  bool has_min = false;
  double min = 0.0;
  bool has_max = false;
  double max = 0.0;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // distance: along this (world, horizontal)
  std::string event;           // event kind: "failsafe", "stopped", "fallen", ...
  double within_s = 0.0;       // event: must happen within this many seconds of the trigger
  std::string after;           // event trigger: "start" | "link_loss" | "push" | ...
  int line = 0;
};

}  // namespace hyperdog::sim
