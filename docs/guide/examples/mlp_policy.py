#!/usr/bin/env python3
"""A feed-forward dodgebench policy: define, train briefly, script and save it.

    python3 docs/guide/examples/mlp_policy.py --out mlp.pt
    build/bin/dodgebench policy-info mlp.pt
    build/bin/dodgebench run --policy mlp.pt --suite dodgedrone-easy

The network reads the `student-v1` observation preset (75 values, no obstacle velocities) and
returns the CTBR command: mass-normalised collective thrust (m/s^2) and body rates (rad/s).
It is trained for a few seconds to imitate a simple controller (`expert` below) that flies
forward at 3 m/s at 2 m height, level, and ignores obstacles: an example of the format, not an
obstacle-avoiding policy. Runs with Debian 12's python3-torch (PyTorch 1.13) on the CPU; the
same seed gives the same weights on a given machine.
"""
import argparse
import json
import math
import time

import torch
from torch import nn

# The observation: preset student-v1 (`dodgebench policy-info student-v1` prints it).
OBS_DIM = 75
ROT, POS, VEL, RATES, BOX, SLOTS = 3, 12, 15, 18, 21, 25  # first index of each part
SLOT_COUNT, SLOT_SIZE = 10, 5  # closest point (body, 3), surface distance, radius
SLOT_PADDING = [10.0, 0.0, 0.0, 10.0, 0.0]  # an empty slot (or one beyond 10 m)
BOUNDS_Y, BOUNDS_Z = (-10.0, 10.0), (0.0, 10.0)  # the open-field course (scenario `bounds`)

# The vehicle the policy is made for: assets/vehicles/dodgedrone.yaml. The evaluator clamps
# every command to [0, THRUST_MAX] and to +-RATE_LIMIT; the network's output stays inside.
MASS = 0.752  # kg, `mass`
GRAVITY = 9.8066  # m/s^2, `gravity`: the hover thrust
# 4 rotors x thrust_map c0 (N s^2/rad^2) x motor_speed_range max (rad/s) squared / mass
THRUST_MAX = 4 * 1.562522e-6 * 2800.0**2 / MASS  # 65.16 m/s^2
RATE_LIMIT = [6.0, 6.0, 2.0]  # rad/s, `body_rate_limit`

CONTROL_HZ = 50
METADATA = {
    "format": "dodgebench-policy/1",
    "name": "guide-mlp",
    "action": "ctbr",
    "control_hz": CONTROL_HZ,
    "recurrent": False,
    "observation": "student-v1",
    "obs_dim": OBS_DIM,
    "action_delay_steps": 1,
    "vehicle_assumed": {"name": "dodgedrone", "mass_kg": MASS},
}


class MlpPolicy(nn.Module):
    """forward(obs [B, 75], physical units) -> command [B, 4], physical units."""

    def __init__(self, obs_mean, obs_std, hidden=64):
        super().__init__()
        # Normalisation lives in the module: the benchmark hands it raw observations.
        self.register_buffer("obs_mean", obs_mean.clone())
        self.register_buffer("obs_std", obs_std.clone())
        self.register_buffer("rate_limit", torch.tensor(RATE_LIMIT))
        self.thrust_max = THRUST_MAX
        # A zero network output gives the hover thrust: sigmoid(hover_logit) = g / THRUST_MAX.
        self.hover_logit = math.log(GRAVITY / (THRUST_MAX - GRAVITY))
        self.net = nn.Sequential(
            nn.Linear(OBS_DIM, hidden), nn.Tanh(),
            nn.Linear(hidden, hidden), nn.Tanh(),
            nn.Linear(hidden, 4),
        )

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        x = torch.clamp((obs - self.obs_mean) / self.obs_std, -10.0, 10.0)
        u = self.net(x)
        # Thrust in (0, THRUST_MAX), body rates in (-RATE_LIMIT, RATE_LIMIT).
        thrust = self.thrust_max * torch.sigmoid(u[:, 0:1] + self.hover_logit)
        rates = self.rate_limit * torch.tanh(u[:, 1:4])
        return torch.cat([thrust, rates], dim=1)


def rotation(roll, pitch, yaw):
    """R_WB = Rz(yaw) Ry(pitch) Rx(roll), batched: [B, 3, 3]."""
    cr, sr = torch.cos(roll), torch.sin(roll)
    cp, sp = torch.cos(pitch), torch.sin(pitch)
    cy, sy = torch.cos(yaw), torch.sin(yaw)
    return torch.stack([
        torch.stack([cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], -1),
        torch.stack([sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], -1),
        torch.stack([-sp, cp * sr, cp * cr], -1),
    ], -2)


def sample_observations(n, gen):
    """n random student-v1 observations around forward flight [n, 75]."""
    u = lambda lo, hi, *shape: lo + (hi - lo) * torch.rand(n, *shape, generator=gen)
    obs = torch.zeros(n, OBS_DIM)
    obs[:, 0] = 3.0  # goal velocity (3, 0, 0)
    R = rotation(u(-0.6, 0.6), u(-0.6, 0.6), u(-0.4, 0.4))
    obs[:, ROT:ROT + 9] = R.transpose(1, 2).reshape(n, 9)  # column-major: body x, y, z in W
    p = torch.stack([u(-1, 61), u(-4, 4), u(0.3, 5)], 1)
    obs[:, POS:POS + 3] = p
    obs[:, VEL:VEL + 3] = torch.stack([u(-1, 6), u(-3, 3), u(-3, 3)], 1)
    obs[:, RATES:RATES + 3] = u(-3, 3, 3)
    obs[:, BOX:BOX + 4] = torch.stack([BOUNDS_Y[0] - p[:, 1], BOUNDS_Y[1] - p[:, 1],
                                       BOUNDS_Z[0] - p[:, 2], BOUNDS_Z[1] - p[:, 2]], 1)
    # Obstacle slots: random obstacles or empty slots (the expert ignores them; so must the net).
    slots = torch.cat([u(-8, 8, SLOT_COUNT, 3), u(0, 10, SLOT_COUNT, 1),
                       u(0, 1.5, SLOT_COUNT, 1)], 2)
    empty = torch.rand(n, SLOT_COUNT, 1, generator=gen) < 0.3
    slots = torch.where(empty, torch.tensor(SLOT_PADDING), slots)
    obs[:, SLOTS:] = slots.reshape(n, SLOT_COUNT * SLOT_SIZE)
    return obs


def expert(obs, speed=3.0, height=2.0):
    """The command to imitate: fly +x at `speed`, hold y = 0, z = `height`, yaw 0 [B, 4]."""
    R = obs[:, ROT:ROT + 9].reshape(-1, 3, 3).transpose(1, 2)  # rows of the column-major data
    p, v = obs[:, POS:POS + 3], obs[:, VEL:VEL + 3]
    a = torch.stack([1.5 * (speed - v[:, 0]),
                     2.0 * (0.0 - p[:, 1]) - 2.0 * v[:, 1],
                     3.0 * (height - p[:, 2]) - 2.5 * v[:, 2] + GRAVITY], 1)  # wanted accel.
    z_b = R[:, :, 2]
    thrust = (a * z_b).sum(1).clamp(0.0, THRUST_MAX)
    # Tilt the body z axis toward a: the error z_b x a/|a|, in body axes, times a gain.
    e_W = torch.cross(z_b, a / a.norm(dim=1, keepdim=True), dim=1)
    e_B = torch.bmm(R.transpose(1, 2), e_W.unsqueeze(2)).squeeze(2)
    yaw = torch.atan2(R[:, 1, 0], R[:, 0, 0])
    rates = torch.stack([8.0 * e_B[:, 0], 8.0 * e_B[:, 1], -2.0 * yaw], 1)
    rates = torch.max(torch.min(rates, torch.tensor(RATE_LIMIT)), -torch.tensor(RATE_LIMIT))
    return torch.cat([thrust.unsqueeze(1), rates], 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default="mlp.pt", help="archive to write (default mlp.pt)")
    parser.add_argument("--steps", type=int, default=1500, help="training steps (default 1500)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    torch.manual_seed(args.seed)  # the initial weights
    torch.set_num_threads(1)  # the same arithmetic on any machine
    gen = torch.Generator().manual_seed(args.seed)  # the training data

    # Normalisation statistics from the training distribution; constant entries keep std 1.
    reference = sample_observations(20000, gen)
    mean, std = reference.mean(0), reference.std(0)
    std = torch.where(std < 1e-6, torch.ones_like(std), std)

    model = MlpPolicy(mean, std)
    optimiser = torch.optim.Adam(model.parameters(), lr=3e-3)
    scale = torch.tensor([GRAVITY] + RATE_LIMIT)  # errors relative to hover thrust, rate limits
    begin = time.monotonic()
    for step in range(args.steps):
        obs = sample_observations(512, gen)
        loss = (((model(obs) - expert(obs)) / scale) ** 2).mean()
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
    seconds = time.monotonic() - begin
    with torch.no_grad():
        test = sample_observations(4096, gen)
        rms = ((model(test) - expert(test)) ** 2).mean(0).sqrt()

    scripted = torch.jit.script(model.eval())
    torch.jit.save(scripted, args.out, _extra_files={"dodgebench.json": json.dumps(METADATA)})
    print(f"trained {args.steps} steps in {seconds:.1f} s; rms error on new samples: thrust "
          f"{rms[0]:.3f} m/s^2, body rates {rms[1]:.3f} {rms[2]:.3f} {rms[3]:.3f} rad/s")
    print(f"wrote {args.out} (observation student-v1, {OBS_DIM} values)")


if __name__ == "__main__":
    main()
