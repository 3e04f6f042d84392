#include "dodge/physics/simulation.h"

#include "dodge/physics/check.h"

namespace dodge {

CommandDelay::CommandDelay(int steps, const Command<double>& fill) {
  DODGE_CHECK(steps >= 0, "delay must be non-negative");
  buffer_.assign(static_cast<size_t>(steps), fill);
}

Command<double> CommandDelay::Push(const Command<double>& next) {
  if (buffer_.empty()) return next;
  Command<double> out = buffer_[head_];
  buffer_[head_] = next;
  head_ = (head_ + 1) % buffer_.size();
  return out;
}

std::vector<Command<double>> ApplyDelay(const std::vector<Command<double>>& commands, int steps) {
  Command<double> zero;  // all fields zero
  if (!commands.empty()) zero.kind = commands.front().kind;
  CommandDelay delay(steps, zero);
  std::vector<Command<double>> applied;
  applied.reserve(commands.size());
  for (const Command<double>& c : commands) applied.push_back(delay.Push(c));
  return applied;
}

void StepWithKeyframes(const VehicleParams& vehicle, const Command<double>& command, double t0,
                       const SimulationOptions& options, QuadState<double>* state,
                       std::vector<DroneKeyframe>* keyframes) {
  keyframes->clear();
  keyframes->push_back({t0, state->p_WB, state->q_WB, state->v_WB});
  Step(vehicle.dynamics(), command, options.dt, options.dynamics, state,
       [&](double elapsed, const QuadState<double>& s) {
         keyframes->push_back({t0 + elapsed, s.p_WB, s.q_WB.normalized(), s.v_WB});
       });
}

std::vector<QuadState<double>> SimulateOpenLoop(const VehicleParams& vehicle,
                                                const QuadState<double>& initial,
                                                const std::vector<Command<double>>& commands,
                                                const SimulationOptions& options) {
  std::vector<QuadState<double>> states;
  states.reserve(commands.size() + 1);
  states.push_back(initial);
  QuadState<double> state = initial;
  for (const Command<double>& command : ApplyDelay(commands, options.delay_steps)) {
    Step(vehicle.dynamics(), command, options.dt, options.dynamics, &state);
    states.push_back(state);
  }
  return states;
}

}  // namespace dodge
