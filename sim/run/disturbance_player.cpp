// Placeholder until disturbances are implemented.

#include "sim/run/disturbance_player.hpp"

#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

ModelSpec with_payloads(const ModelSpec& model, const std::vector<Payload>&) { return model; }

DisturbancePlayer::DisturbancePlayer(const Disturbances& d, const std::string& path, World& world, Robot& robot,
                                     HyperdogTwin* twin)
    : d_(d), world_(world), robot_(robot), twin_(twin) {
  if (!d.empty()) throw ScenarioError(path + ": disturbances are not implemented yet");
}

void DisturbancePlayer::before_step(int64_t) {}

}  // namespace hyperdog::sim
