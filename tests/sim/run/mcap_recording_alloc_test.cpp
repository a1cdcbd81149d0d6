// Recording a run as MCAP allocates nothing per step once its buffers have grown: the
// controller, IMU and event topics of every step, through the writer's chunk buffer (the
// telemetry-row topics' verdicts read ExpectationTracker::live(), which builds strings, so the
// guarded steps here are the ones between rows).

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>

#include "sim/run/expectations.hpp"
#include "sim/run/mcap_recording.hpp"
#include "sim/run/protection_events.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/run/stance_slip.hpp"
#include "tests/common/alloc_guard.hpp"

namespace hyperdog::sim {
namespace {

TEST(McapRecordingAlloc, StepsBetweenTelemetryRowsAllocateNothing) {
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  StanceSlip slip(sim.model(), sim.feet().links);
  ExpectationTracker expectations(s, sim);
  ProtectionEvents events(sim);
  const std::string path = (std::filesystem::temp_directory_path() / "mcap_recording_alloc_test.mcap").string();
  McapRecording rec(sim, path, mcap::Compression::kZstd, s.model_path);
  rec.start(sim, expectations);
  const auto step = [&](bool row) {
    sim.step();
    slip.update(sim.robot(), s.timestep_s);
    events.update(sim);
    expectations.update(sim, slip);
    rec.after_step(sim, row, events, expectations);
  };
  // Five simulated seconds with every topic (the writer has closed chunks, its buffers are at
  // their size), then the trot's steps without rows, guarded (no chunk closes in them).
  for (int64_t k = 1; k <= 5000; ++k) step(k % 10 == 0);
  {
    hyperdog::test::LimitMalloc guard;
    for (int64_t k = 5001; k <= 5500; ++k) step(false);
  }
  rec.finish(static_cast<uint64_t>(sim.steps()) * 1000000, expectations.results());
  EXPECT_TRUE(std::filesystem::exists(path));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hyperdog::sim
