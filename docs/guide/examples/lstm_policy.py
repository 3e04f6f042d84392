#!/usr/bin/env python3
"""A recurrent (LSTM) dodgebench policy: define, train briefly, script and save it.

    python3 docs/guide/examples/lstm_policy.py --out lstm.pt
    build/bin/dodgebench policy-info lstm.pt
    build/bin/dodgebench run --policy lstm.pt --suite dodgedrone-easy

The network reads a small component list (19 values: velocity, R_WB, the distances to the
side and height bounds, body rates; no x position, so nothing depends on how far along the
course it is) and returns the CTBR command: mass-normalised collective thrust (m/s^2) and body
rates (rad/s). It is trained for a few seconds, on whole flights from the zero state, to
imitate a simple controller (`expert` below) that flies forward at 3 m/s at 2 m height, level,
and ignores obstacles. That target needs no memory: the example shows the recurrent interface
(the state list, state_shapes, the reset at every episode start), not what memory is good for.
The training flights come from a simplified quadrotor model in this file, not from the
benchmark. An example of the format, not an obstacle-avoiding policy. Runs with Debian 12's
python3-torch (PyTorch 1.13) on the CPU; the same seed gives the same weights on a given machine.
"""
import argparse
import json
import math
import time
from typing import List, Tuple

import torch
from torch import nn

# The observation: a component list (dodgebench policy-info lstm.pt prints it index by index).
OBSERVATION = [
    {"component": "velocity", "frame": "world", "size": 3},               # 0-2   v_WB (m/s)
    {"component": "rotation_matrix", "order": "column_major", "size": 9},  # 3-11  R_WB
    {"component": "world_box_distance", "faces": ["y_min", "y_max", "z_min", "z_max"],
     "size": 4},                                                          # 12-15 bound - p (m)
    {"component": "body_rates", "size": 3},                               # 16-18 w_WB_B (rad/s)
]
OBS_DIM = 19
BOUNDS_Y, BOUNDS_Z = (-10.0, 10.0), (0.0, 10.0)  # the course (every built-in suite's bounds)
HIDDEN = 32

# The vehicle the policy is made for: assets/vehicles/dodgedrone.yaml. The evaluator clamps
# every command to [0, THRUST_MAX] and to +-RATE_LIMIT; the network's output stays inside.
MASS = 0.752  # kg, `mass`
GRAVITY = 9.8066  # m/s^2, `gravity`: the hover thrust
# 4 rotors x thrust_map c0 (N s^2/rad^2) x motor_speed_range max (rad/s) squared / mass
THRUST_MAX = 4 * 1.562522e-6 * 2800.0**2 / MASS  # 65.16 m/s^2
RATE_LIMIT = [6.0, 6.0, 2.0]  # rad/s, `body_rate_limit`
RATE_GAIN = [20.0, 20.0, 40.0]  # 1/s, `rate_controller_gain` (for the training model)
MOTOR_TAU = 0.033  # s, `motor_time_constant` (for the training model)

CONTROL_HZ = 50
DT = 1.0 / CONTROL_HZ
ACTION_DELAY = 1  # steps; the training model applies each command one step late, as declared
METADATA = {
    "format": "dodgebench-policy/1",
    "name": "guide-lstm",
    "action": "ctbr",
    "control_hz": CONTROL_HZ,
    "recurrent": True,
    # h and c of a one-layer nn.LSTM: [layers, batch, hidden], the batch (1) at index 1.
    "state_shapes": [[1, 1, HIDDEN], [1, 1, HIDDEN]],
    "observation": OBSERVATION,
    "obs_dim": OBS_DIM,
    "action_delay_steps": ACTION_DELAY,
    "vehicle_assumed": {"name": "dodgedrone", "mass_kg": MASS},
}


class LstmPolicy(nn.Module):
    """forward(obs [B, 19], state [h, c]) -> (command [B, 4], [h, c]), physical units."""

    def __init__(self, obs_mean, obs_std):
        super().__init__()
        # Normalisation lives in the module: the benchmark hands it raw observations.
        self.register_buffer("obs_mean", obs_mean.clone())
        self.register_buffer("obs_std", obs_std.clone())
        self.register_buffer("rate_limit", torch.tensor(RATE_LIMIT))
        self.thrust_max = THRUST_MAX
        # A zero network output gives the hover thrust: sigmoid(hover_logit) = g / THRUST_MAX.
        self.hover_logit = math.log(GRAVITY / (THRUST_MAX - GRAVITY))
        self.encoder = nn.Sequential(nn.Linear(OBS_DIM, 64), nn.Tanh())
        self.lstm = nn.LSTM(64, HIDDEN)
        self.head = nn.Linear(HIDDEN, 4)

    def steps(self, obs: torch.Tensor, h: torch.Tensor,
              c: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """obs [T, B, 19] -> commands [T, B, 4] and the state after the last step."""
        x = self.encoder(torch.clamp((obs - self.obs_mean) / self.obs_std, -10.0, 10.0))
        y, (h, c) = self.lstm(x, (h, c))
        u = self.head(y)
        # Thrust in (0, THRUST_MAX), body rates in (-RATE_LIMIT, RATE_LIMIT).
        thrust = self.thrust_max * torch.sigmoid(u[:, :, 0:1] + self.hover_logit)
        rates = self.rate_limit * torch.tanh(u[:, :, 1:4])
        return torch.cat([thrust, rates], dim=2), h, c

    def forward(self, obs: torch.Tensor,
                state: List[torch.Tensor]) -> Tuple[torch.Tensor, List[torch.Tensor]]:
        # One control step. The benchmark passes zeros of state_shapes at every episode start
        # and gives back, at the next step, the list returned here.
        command, h, c = self.steps(obs.unsqueeze(0), state[0], state[1])
        return command[0], [h, c]


def skew(w):
    """[B, 3] -> [B, 3, 3] with skew(w) x = w x x."""
    z = torch.zeros_like(w[:, 0])
    return torch.stack([torch.stack([z, -w[:, 2], w[:, 1]], 1),
                        torch.stack([w[:, 2], z, -w[:, 0]], 1),
                        torch.stack([-w[:, 1], w[:, 0], z], 1)], 1)


def rotate(R, w, dt):
    """R_WB after turning at body rates w for dt (Rodrigues' formula)."""
    angle = (w.norm(dim=1) * dt).clamp(min=1e-9)[:, None, None]
    K = skew(w * dt) / angle
    step = torch.eye(3) + torch.sin(angle) * K + (1 - torch.cos(angle)) * torch.bmm(K, K)
    return torch.bmm(R, step)


def observe(p, v, R, w):
    """The 19 values of OBSERVATION [B, 19]; R_WB column-major (body x, y, z axes in W)."""
    box = torch.stack([BOUNDS_Y[0] - p[:, 1], BOUNDS_Y[1] - p[:, 1],
                       BOUNDS_Z[0] - p[:, 2], BOUNDS_Z[1] - p[:, 2]], 1)
    return torch.cat([v, R.transpose(1, 2).reshape(-1, 9), box, w], 1)


def expert(p, v, R):
    """The command to imitate: fly +x at 3 m/s, hold y = 0, z = 2 m, yaw 0 [B, 4]."""
    a = torch.stack([1.5 * (3.0 - v[:, 0]),
                     2.0 * (0.0 - p[:, 1]) - 2.0 * v[:, 1],
                     3.0 * (2.0 - p[:, 2]) - 2.5 * v[:, 2] + GRAVITY], 1)  # wanted accel.
    z_b = R[:, :, 2]
    thrust = (a * z_b).sum(1).clamp(0.0, THRUST_MAX)
    # Tilt the body z axis toward a: the error z_b x a/|a|, in body axes, times a gain.
    e_W = torch.cross(z_b, a / a.norm(dim=1, keepdim=True), dim=1)
    e_B = torch.bmm(R.transpose(1, 2), e_W.unsqueeze(2)).squeeze(2)
    yaw = torch.atan2(R[:, 1, 0], R[:, 0, 0])
    rates = torch.stack([8.0 * e_B[:, 0], 8.0 * e_B[:, 1], -2.0 * yaw], 1)
    limit = torch.tensor(RATE_LIMIT)
    return torch.cat([thrust.unsqueeze(1), torch.max(torch.min(rates, limit), -limit)], 1)


def flights(n, steps, gen):
    """n flights of `steps` control steps from rest, flown by the expert plus exploration noise
    on a simplified model (rigid body, first-order rate loop and motors, no drag), with the
    command applied ACTION_DELAY steps late. Returns observations [T, n, 15] and the expert's
    commands for them [T, n, 4]."""
    u = lambda lo, hi, *shape: lo + (hi - lo) * torch.rand(n, *shape, generator=gen)
    p = torch.stack([u(-1, 1), u(-2, 2), u(0.5, 3)], 1)
    v = torch.zeros(n, 3)  # every episode starts at rest
    yaw = u(-0.3, 0.3)
    R = torch.zeros(n, 3, 3)
    R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1], R[:, 2, 2] = (
        torch.cos(yaw), -torch.sin(yaw), torch.sin(yaw), torch.cos(yaw), 1.0)
    w = torch.zeros(n, 3)
    thrust = torch.full((n,), GRAVITY)  # motors at hover speed
    pending = [torch.zeros(n, 4)] * ACTION_DELAY  # zero-thrust commands first, as the benchmark
    noise = torch.zeros(n, 4)
    scale = torch.tensor([2.0, 1.0, 1.0, 0.3])
    gain, substeps = torch.tensor(RATE_GAIN), 4
    obs, labels = [], []
    for _ in range(steps):
        obs.append(observe(p, v, R, w))
        label = expert(p, v, R)
        labels.append(label)
        noise = 0.9 * noise + 0.3 * scale * torch.randn(n, 4, generator=gen)  # slow drift
        pending.append(label + noise)
        applied = pending.pop(0)
        h = DT / substeps
        for _ in range(substeps):
            thrust = thrust + (applied[:, 0].clamp(0, THRUST_MAX) - thrust) * (h / MOTOR_TAU)
            w_cmd = torch.max(torch.min(applied[:, 1:], torch.tensor(RATE_LIMIT)),
                              -torch.tensor(RATE_LIMIT))
            w = w + gain * (w_cmd - w) * h
            acc = thrust[:, None] * R[:, :, 2] - torch.tensor([0.0, 0.0, GRAVITY])
            p, v = p + v * h + 0.5 * acc * h * h, v + acc * h
            R = rotate(R, w, h)
    return torch.stack(obs), torch.stack(labels)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default="lstm.pt", help="archive to write (default lstm.pt)")
    parser.add_argument("--steps", type=int, default=150, help="training steps (default 150)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    torch.manual_seed(args.seed)  # the initial weights
    torch.set_num_threads(1)  # the same arithmetic on any machine
    gen = torch.Generator().manual_seed(args.seed)  # the training flights

    begin = time.monotonic()
    with torch.no_grad():
        obs, labels = flights(256, 150, gen)  # 256 flights of 3 s
        flat = obs.reshape(-1, OBS_DIM)
        mean, std = flat.mean(0), flat.std(0)
        std = torch.where(std < 1e-6, torch.ones_like(std), std)
    model = LstmPolicy(mean, std)
    optimiser = torch.optim.Adam(model.parameters(), lr=1e-2)
    scale = torch.tensor([GRAVITY] + RATE_LIMIT)  # errors relative to hover thrust, rate limits
    zeros = torch.zeros(1, 32, HIDDEN)
    for step in range(args.steps):
        # 32 whole flights, each from the zero state, as every episode starts.
        pick = torch.randint(0, obs.shape[1], (32,), generator=gen)
        out, _, _ = model.steps(obs[:, pick], zeros, zeros)
        loss = (((out - labels[:, pick]) / scale) ** 2).mean()
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
    seconds = time.monotonic() - begin
    with torch.no_grad():
        test_obs, test_labels = flights(64, 150, gen)
        out, _, _ = model.steps(test_obs, torch.zeros(1, 64, HIDDEN), torch.zeros(1, 64, HIDDEN))
        rms = ((out - test_labels) ** 2).reshape(-1, 4).mean(0).sqrt()

    scripted = torch.jit.script(model.eval())
    torch.jit.save(scripted, args.out, _extra_files={"dodgebench.json": json.dumps(METADATA)})
    print(f"trained {args.steps} steps in {seconds:.1f} s; rms error on new flights: thrust "
          f"{rms[0]:.3f} m/s^2, body rates {rms[1]:.3f} {rms[2]:.3f} {rms[3]:.3f} rad/s")
    print(f"wrote {args.out} (observation: velocity, rotation_matrix, world_box_distance, "
          f"body_rates; {OBS_DIM} values)")


if __name__ == "__main__":
    main()
