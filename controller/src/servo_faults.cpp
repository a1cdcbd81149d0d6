// Servo fault monitor: tracking error against a short command history, filtered speed and
// current, and one timer per fault condition and channel.
#include "hyperdog/controller/servo_faults.hpp"

#include <algorithm>
#include <cmath>

namespace hyperdog::controller {
namespace {

// A condition that must hold for `hold_us` before it counts; returns true once it has.
bool held(bool now, bool& on, uint64_t& since_us, uint64_t t_us, uint32_t hold_us) {
  if (now && !on) since_us = t_us;
  on = now;
  return now && t_us - since_us >= hold_us;
}

}  // namespace

bool servo_faults_step(const ServoFaultParams& p, ServoFaultState& s, bool driven,
                       const std::array<float, kNumJoints>& commanded_rad,
                       const std::array<float, kNumJoints>& measured_rad,
                       const std::array<float, kNumJoints>& current_A, uint64_t t_us, float dt_s) {
  // Off, or servos limp: nothing to judge; the history restarts at the next driven step.
  if (!p.enabled || !driven) {
    s.primed = false;
    for (ServoChannelMonitor& m : s.channel) {
      m.dead_on = m.stuck_on = m.weak_on = m.quiet_on = false;
      m.error_rad = 0.0f;
    }
    return false;
  }

  // History: one slot every window / slots; the newest slot follows the latest step.
  const uint32_t slot_us = std::max<uint32_t>(p.window_us / kServoFaultHistorySlots, 1u);
  if (!s.primed) {
    for (int c = 0; c < kNumJoints; ++c) {
      ServoChannelMonitor& m = s.channel[c];
      m.command_rad.fill(commanded_rad[c]);
      if (std::isfinite(measured_rad[c])) m.measured_rad.fill(measured_rad[c]);
      m.speed_radps = 0.0f;
      if (std::isfinite(current_A[c])) m.current_A = current_A[c];
    }
    s.primed = true;
    s.last_slot_us = t_us;
    s.slot_time_us.fill(t_us);
    s.newest_slot = 0;
  } else if (t_us - s.last_slot_us >= slot_us) {
    s.newest_slot = (s.newest_slot + 1) % kServoFaultHistorySlots;
    s.last_slot_us = t_us;
  }
  s.slot_time_us[s.newest_slot] = t_us;
  const int oldest = (s.newest_slot + 1) % kServoFaultHistorySlots;
  const uint64_t age_us = t_us - s.slot_time_us[oldest];

  // First-order filter on the current.
  const float tau_s = static_cast<float>(p.filter_us) * 1e-6f;
  const float alpha = dt_s > 0.0f ? dt_s / (tau_s + dt_s) : 1.0f;
  bool new_fault = false;
  for (int c = 0; c < kNumJoints; ++c) {
    ServoChannelMonitor& m = s.channel[c];
    const float q = measured_rad[c], i = current_A[c];
    if (!std::isfinite(q) || !std::isfinite(i) || !std::isfinite(commanded_rad[c])) continue;
    m.command_rad[s.newest_slot] = commanded_rad[c];
    m.measured_rad[s.newest_slot] = q;
    m.current_A += alpha * (i - m.current_A);
    // Speed over the window: the potentiometer's noise differentiated over tens of ms, not one step.
    m.speed_radps = age_us > 0 ? (q - m.measured_rad[oldest]) / (static_cast<float>(age_us) * 1e-6f) : 0.0f;

    // Tracking error: how far the angle is outside every command of the window (the servo
    // sees a command up to one PWM frame late), signed toward the commands.
    const auto [lo, hi] = std::minmax_element(m.command_rad.begin(), m.command_rad.end());
    const float e = q < *lo ? *lo - q : (q > *hi ? *hi - q : 0.0f);
    m.error_rad = std::abs(e);

    // The current full drive toward the command draws at this speed (back-EMF): stall current
    // at rest, none at the no-load speed, more when back-driven.
    const float toward_radps = e >= 0.0f ? m.speed_radps : -m.speed_radps;
    const float full_drive_A = std::max(p.stall_current_A * (1.0f - toward_radps / p.no_load_speed_radps), 0.0f);
    const float current = std::abs(m.current_A);

    // The three conditions, each held for its time.
    const bool quiet = current < p.dead_current_max_A;
    const bool dead = quiet && m.error_rad > p.dead_error_min_rad;
    // Stuck: the angle stays within a band around where it was when the condition began (a
    // jam rocks within its compliance; a leg blocked by the ground keeps closing in), and the
    // current stays flat: beyond the full-drive error the drive is saturated, so a jammed
    // motor (no back-EMF) draws supply / winding resistance, while a loaded healthy servo
    // turns with its load and its current swings with its speed.
    bool stuck = m.error_rad > p.stuck_error_min_rad && current >= p.stuck_current_ratio_min * full_drive_A;
    if (stuck && !m.stuck_on) {
      m.stuck_anchor_rad = q;
      m.stuck_current_lo_A = m.stuck_current_hi_A = current;
    }
    m.stuck_current_lo_A = std::min(m.stuck_current_lo_A, current);
    m.stuck_current_hi_A = std::max(m.stuck_current_hi_A, current);
    stuck = stuck && std::abs(q - m.stuck_anchor_rad) <= p.stuck_motion_max_rad;
    if (p.stuck_flat_current)
      stuck = stuck && m.stuck_current_hi_A - m.stuck_current_lo_A <= p.stuck_current_spread_max_A;
    const bool weak = m.error_rad > p.weak_error_min_rad && full_drive_A >= p.weak_full_drive_min_A &&
                      current >= p.dead_current_max_A && current < p.weak_current_ratio_max * full_drive_A;
    // Dead also when the current stays below idle however well the angle follows.
    const bool quiet_held = held(quiet, m.quiet_on, m.quiet_since_us, t_us, p.dead_quiet_time_us);
    const bool dead_held =
        held(dead, m.dead_on, m.dead_since_us, t_us, p.dead_time_us) || (p.dead_quiet_time_us > 0 && quiet_held);
    const bool stuck_held = held(stuck, m.stuck_on, m.stuck_since_us, t_us, p.stuck_time_us);
    const bool weak_held = held(weak, m.weak_on, m.weak_since_us, t_us, p.weak_time_us);
    if (m.kind != ServoFaultKind::kNone) continue;
    if (dead_held)
      m.kind = ServoFaultKind::kDead;
    else if (stuck_held)
      m.kind = ServoFaultKind::kStuck;
    else if (weak_held)
      m.kind = ServoFaultKind::kWeak;
    new_fault = new_fault || m.kind != ServoFaultKind::kNone;
  }
  return new_fault;
}

bool servo_faults_any(const ServoFaultState& s) {
  return std::any_of(s.channel.begin(), s.channel.end(),
                     [](const ServoChannelMonitor& m) { return m.kind != ServoFaultKind::kNone; });
}

bool servo_faults_clear_possible(const ServoFaultParams& p, const ServoFaultState& s) {
  return std::all_of(s.channel.begin(), s.channel.end(), [&p](const ServoChannelMonitor& m) {
    return m.kind == ServoFaultKind::kNone ||
           (!m.dead_on && !m.stuck_on && !m.weak_on && m.error_rad < p.weak_error_min_rad &&
            std::abs(m.current_A) >= p.dead_current_max_A);
  });
}

void servo_faults_clear(ServoFaultState& s) {
  for (ServoChannelMonitor& m : s.channel) m.kind = ServoFaultKind::kNone;
}

}  // namespace hyperdog::controller
