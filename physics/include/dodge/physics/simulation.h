// Open-loop simulation of a command sequence, with the options DodgeDrone's environment had:
// an action delay of N control steps (the first N applied commands are all zeros: thrust 0,
// rates 0, not hover) and whatever initial motor speeds the caller sets (DodgeDrone: 0 rad/s).
#pragma once

#include <vector>

#include "dodge/physics/collision_world.h"
#include "dodge/physics/quadrotor.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

struct SimulationOptions {
  double dt = 0.02;     // s, control step: each command is held this long
  int delay_steps = 0;  // commands are applied this many steps late
  DynamicsOptions dynamics;
};

// A fixed-length delay line: Push(next) returns the command to apply now. It starts filled with
// `fill` (DodgeDrone: all-zero CTBR, i.e. thrust 0 with the rate controller holding 0 rad/s).
class CommandDelay {
 public:
  CommandDelay(int steps, const Command<double>& fill);
  Command<double> Push(const Command<double>& next);
  // The command the next Push returns; nullptr when the line has no delay.
  const Command<double>* Next() const { return buffer_.empty() ? nullptr : &buffer_[head_]; }

 private:
  std::vector<Command<double>> buffer_;  // ring of `steps` pending commands
  size_t head_ = 0;
};

// The commands as a delay of `steps` applies them: the first `steps` are zero commands of the
// sequence's kind, then the sequence shifted (same length).
std::vector<Command<double>> ApplyDelay(const std::vector<Command<double>>& commands, int steps);

// One control step starting at time t0 that also records the drone's path for the collision
// checker: `keyframes` is cleared and filled with the start state and the state after each
// sub-step (times t0 .. t0 + dt).
void StepWithKeyframes(const VehicleParams& vehicle, const Command<double>& command, double t0,
                       const SimulationOptions& options, QuadState<double>* state,
                       std::vector<DroneKeyframe>* keyframes);

// Applies `options.delay_steps` with ApplyDelay. Returns commands.size() + 1 states: the initial
// one, then the state after each step.
std::vector<QuadState<double>> SimulateOpenLoop(const VehicleParams& vehicle,
                                                const QuadState<double>& initial,
                                                const std::vector<Command<double>>& commands,
                                                const SimulationOptions& options);

}  // namespace dodge
