// Gait generator: per-leg paw offsets from the neutral points, from integer-microsecond time.
// Trot (1), walk with body lean (2), short-swing trot (3), give-hand (0).
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/params.hpp"
#include "hyperdog/controller/teleop.hpp"

namespace hyperdog::controller {

/// What the gait is doing.
enum class GaitMode : uint8_t {
  kStopped = 0,      // all paws down, no motion
  kWalking = 1,      // a cyclic gait runs (trot, walk, short trot)
  kStopping = 2,     // no new swings; swinging legs finish, then kStopped
  kGiveHand = 3,     // give-hand: body shifted, FR paw follows the right stick
  kGiveHandEnd = 4,  // FR paw back down, then the body shift back, then kStopped
};

/// Gait command for one step (from teleop and the failsafes).
struct GaitCommand {
  bool walk = false;  // run the selected gait
  GaitType gait_type = GaitType::kTrot;
  float step_x_m = 0, step_y_m = 0;      // stride (x forward; y sideways or turning) [m]
  float swing_height_m = 0;              // paw lift [m]
  bool side_rotation = false;            // step_y turns the body instead of moving it sideways
  float turn_rad = 0;                    // extra turn per stride about the body origin (velocity loop) [rad]
  std::array<bool, kNumLegs> contact{};  // paw contact estimate (feedback), for early touchdown
  float placement_y_m = 0;               // sideways offset of the linear swings' landings (placement.hpp) [m]
};

/// One leg's current motion segment (a swing or a stance), linear in time.
struct GaitLegState {
  bool in_swing = false;
  bool moving = false;                // false: the paw holds `start_m` (stopped/stopping)
  uint64_t begin_us = 0, end_us = 0;  // segment time window [us]
  std::array<float, 2> start_m{};     // x, y offset at the segment begin [m]
  std::array<float, 2> target_m{};    // x, y offset at the segment end [m]
  float lift_m = 0;                   // swing height latched at lift-off [m]
  float placed_y_m = 0;               // linear swing: the placement its target holds [m]
  Vec3f offset_m{};                   // current offset (x, y, z up) from the neutral point [m]
  // Touchdown matching (GaitParams::touchdown_matching).
  bool matched = false;          // this segment runs matched (latched at its start)
  std::array<float, 2> v_mps{};  // swing: stance velocity at lift-off and touchdown [m/s]
  float z_start_m = 0;           // swing: height at lift-off; stance: at touchdown [m]
  bool landed_early = false;     // the scheduled swing ended at a contact (now a stance)
  uint32_t settle_us = 0;        // swing: its last part, down at the stance velocity [us]
  float settle_lift = 0;         // swing: the settle starts at this fraction of lift_m
  float ease = 0;                // linear swing: GaitParams::swing_ease latched at lift-off
};

/// Gait output: per-leg offsets in the level "ground" frame of the body, plus the shift.
struct GaitOutput {
  std::array<Vec3f, kNumLegs> paw_offset_m{};  // from the neutral point, z up [m]
  std::array<bool, kNumLegs> in_swing{};
  float shift_x_m = 0, shift_y_m = 0;                // body shift over the paws [m]
  bool walking = false;                              // mode is kWalking
  float vx_mps = 0, vy_mps = 0, yaw_rate_radps = 0;  // commanded body velocity
};

/// All gait memory.
struct GaitState {
  GaitMode mode = GaitMode::kStopped;
  GaitType gait_type = GaitType::kTrot;  // gait in use (a change waits for kStopped)
  uint64_t t0_us = 0;                    // cycle origin of the running gait [us]
  uint64_t last_us = 0;                  // time of the previous step [us]
  std::array<GaitLegState, kNumLegs> leg{};
  float shift_x_m = 0, shift_y_m = 0;  // body shift over the paws (walk lean, give hand) [m]
  // Frame hold (GaitParams::frame_hold_us): the time the held output was evaluated at, and it.
  uint64_t held_us = 0;
  GaitOutput held_out{};
};

/// Cycle and swing window of the cyclic gaits, for the generator and for tests.
struct GaitSchedule {
  uint32_t cycle_us = 0;                            // full cycle [us]
  uint32_t swing_us = 0;                            // one leg's swing [us]
  std::array<uint32_t, kNumLegs> swing_start_us{};  // swing start within the cycle [us]
  uint32_t start_phase_us = 0;                      // phase the gait starts at
};

/// Schedule of gait type `type` (trot, walk, short trot).
GaitSchedule gait_schedule(const GaitParams& p, GaitType type);

/// The trots: type 1 (the classic trot) and type 3 (the short-swing trot).
inline bool is_trot(GaitType t) {
  return t == GaitType::kTrot || t == GaitType::kShortTrot;
}

/// Classic-trot touchdowns: whether the classic trot lands matched (`on`: the last answer).
/// gait.trot_matching is on, the classic trot is commanded and the stick's strides (`stick`,
/// before any velocity trim) are within gait.trot_matching_on_stride_m; it stays on up to
/// gait.trot_matching_off_stride_m.
bool trot_matching_step(const GaitParams& p, const GaitCommand& stick, bool on);

/// Trotting in place: how long the stick has been centred in a trot.
struct GaitRestState {
  bool centred = false;   // the last step's stick was centred in a trot
  uint64_t since_us = 0;  // since when [us]
};

/// Trotting in place: gait.rest_touchdowns is on, a trot (type 1 or 3) is commanded and the
/// stick's strides (`stick`, before any velocity trim) have been within gait.rest_max_stride_m
/// for gait.rest_delay_us; a stride ends it at once.
bool gait_rest_step(const GaitParams& p, GaitRestState& s, const GaitCommand& stick, uint64_t time_us);

/// The parameters a trot in place of gait `type` runs with: `p` with matched touchdowns, the
/// rest settle (its fraction of the type's swing) and at least the rest fraction of the
/// balance shift.
GaitParams rest_gait_params(const GaitParams& p, GaitType type);

/// Reset: stopped, every paw at its neutral point.
void gait_init(GaitState& s);

/// Advance the gait to `time_us`. `neutral_xy_m` are the paws' neutral points (body frame,
/// used to turn on the spot).
void gait_step(const GaitParams& p, GaitState& s, const GaitCommand& cmd,
               const std::array<std::array<float, 2>, kNumLegs>& neutral_xy_m, uint64_t time_us, GaitOutput& out);

}  // namespace hyperdog::controller
