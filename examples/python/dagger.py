"""DAgger from Python: an MLP learns builtin:reactive's commands on the easy level from what
the expert reads, is exported as a dodgebench-policy/1 archive and scored on the frozen
dodgedrone-easy test suite next to the expert.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/dagger.py --out dagger.pt

Round 0 flies the expert; every later round flies the student (the expert taking a share
0.5^round of the steps) and labels the states it visits with the expert's actions
(env.expert_actions), aggregates them and fits again."""

import argparse
import time

import numpy as np
import torch

import dodgebench

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--out", default="dagger.pt")
parser.add_argument("--rounds", type=int, default=20)
parser.add_argument("--steps", type=int, default=500, help="control steps per round")
parser.add_argument("--epochs", type=int, default=3, help="passes over the data per round")
parser.add_argument("--envs", type=int, default=32)
parser.add_argument("--expert", default="builtin:reactive")
parser.add_argument("--seed", type=int, default=1)
parser.add_argument("--scenarios", type=int, default=1000,
                    help="training-seed scenarios to draw from (few: the student learns them by heart)")
args = parser.parse_args()
torch.manual_seed(args.seed)
mix = np.random.default_rng(args.seed)
torch.set_num_threads(2)
start = time.time()

# What the expert reads, for a student that can imitate it: the drone's state, the six bound
# distances, the command the action delay applies next, and the 16 nearest obstacles with their
# positions, sizes, nearest points and velocities (the velocities make it `+velocities`, the
# class of builtin:reactive itself; drop "velocity_world" and its 3 padding values for a
# `state` student). What this script reaches: docs/experiments/README.md#python-dagger.
OBSERVATION = [
    {"component": "position"},
    {"component": "velocity", "frame": "world"},
    {"component": "rotation_matrix", "order": "column_major"},
    {"component": "body_rates"},
    {"component": "world_box_distance",
     "faces": ["x_min", "x_max", "y_min", "y_max", "z_min", "z_max"]},
    {"component": "pending_command"},
    {"component": "obstacles", "count": 16,
     "fields": ["relative_position_world", "radius", "velocity_world", "surface_distance",
                "closest_point_world"],
     "sort": "surface_distance", "clip_range": 12, "beyond_range": "pad",
     "padding": [0, 0, 0, 0, 0, 0, 0, 12, 0, 0, 0]},
]
env = dodgebench.VecEnv(args.envs, scenarios=["easy"], observation=OBSERVATION, seed=args.seed,
                        scenarios_per_level=args.scenarios)
obs, _ = env.reset()
size = env.single_observation_space.shape[0]


class Student(torch.nn.Module):
    """Normalised observation -> MLP -> ctbr action in [-1, 1]^4 -> command (thrust, rates).
    The network predicts the action in units of the labels' spread (the expert's actions are
    mostly small: fitting them unscaled leaves the network near zero)."""

    def __init__(self, mean, std, label_mean, label_std, scales):
        super().__init__()
        self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(std, dtype=torch.float32))
        self.register_buffer("label_mean", torch.as_tensor(label_mean, dtype=torch.float32))
        self.register_buffer("label_std", torch.as_tensor(label_std, dtype=torch.float32))
        self.net = torch.nn.Sequential(torch.nn.Linear(size, 256), torch.nn.Tanh(),
                                       torch.nn.Linear(256, 256), torch.nn.Tanh(),
                                       torch.nn.Linear(256, 4))
        self.hover = float(scales["thrust_hover"])
        self.thrust_scale = float(scales["thrust_scale"])
        self.register_buffer("rate_scale", torch.tensor(scales["rate_scale"], dtype=torch.float32))

    def scaled(self, obs):
        return self.net(torch.clamp((obs - self.mean) / self.std, -10.0, 10.0))

    def action(self, obs):
        return torch.clamp(self.scaled(obs) * self.label_std + self.label_mean, -1.0, 1.0)

    def forward(self, obs):
        a = self.action(obs.float())
        thrust = torch.clamp(self.hover + a[:, 0:1] * self.thrust_scale, min=0.0)
        return torch.cat([thrust, a[:, 1:4] * self.rate_scale], dim=1)


inputs, labels = [], []
student = None
for round_ in range(args.rounds):
    finished = successes = 0
    for _ in range(args.steps):
        label = env.expert_actions(args.expert)
        inputs.append(np.array(obs))
        labels.append(np.array(label))
        if student is None:
            act = label
        else:  # the student, with the expert in control of a share 0.5^round of the steps
            with torch.no_grad():
                act = student.action(torch.from_numpy(np.array(obs))).numpy()
            expert_turn = mix.random((args.envs, 1)) < 0.5 ** round_
            act = np.where(expert_turn, label, act)
        obs, reward, terminated, truncated, info = env.step(act)
        ended = info["_final_observation"]
        finished += int(ended.sum())
        successes += int(info["success"].sum())
    X = torch.from_numpy(np.concatenate(inputs))
    Y = torch.from_numpy(np.concatenate(labels))
    if student is None:
        std, label_std = X.std(0), Y.std(0)
        student = Student(X.mean(0), torch.where(std > 1e-6, std, torch.ones_like(std)),
                          Y.mean(0), torch.clamp(label_std, min=1e-3), env.ctbr_scales())
    optimiser = torch.optim.Adam(student.net.parameters(), lr=1e-3)
    for epoch in range(args.epochs):
        order = torch.randperm(len(X))
        for k in range(0, len(X), 1024):
            batch = order[k:k + 1024]
            target = (Y[batch] - student.label_mean) / student.label_std
            loss = torch.nn.functional.mse_loss(student.scaled(X[batch]), target)
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
    flown = "expert" if round_ == 0 else "student"
    print(f"round {round_}: {flown} flew {finished} episodes, {successes} reached the goal; "
          f"{len(X)} labels, loss {loss.item():.4f}, {time.time() - start:.0f} s", flush=True)

description = dodgebench.save_policy(student.eval(), args.out, observation=OBSERVATION,
                                     name="DAgger student of " + args.expert)
print(f"wrote {args.out}")
for policy in (args.out, args.expert):
    rows = dodgebench.evaluate(policy, suites=["dodgedrone-easy"], threads=2)
    rate = sum(r["success"] == "1" for r in rows) / len(rows)
    print(f"{policy} on dodgedrone-easy: {100 * rate:.0f} % of {len(rows)}", flush=True)
print(f"total {time.time() - start:.0f} s")
