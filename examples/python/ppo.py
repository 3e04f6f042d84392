"""PPO from scratch in PyTorch on dodgebench.VecEnv: a Gaussian policy on the ctbr action and a
value network, trained for a wall-time budget, then exported as a dodgebench-policy/1 archive
and scored on the frozen dodgedrone-easy test suite.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/ppo.py --minutes 30 --out ppo.pt

Generalised advantage estimation bootstraps from the value of the last observation of an
episode cut by the time limit (info["final_observation"]), not from the next episode's first;
a goal, a contact or leaving the bounds ends the return."""

import argparse
import time

import numpy as np
import torch

import dodgebench

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--out", default="ppo.pt")
parser.add_argument("--minutes", type=float, default=30.0, help="training wall-time budget")
parser.add_argument("--envs", type=int, default=64)
parser.add_argument("--horizon", type=int, default=64, help="steps per environment per update")
parser.add_argument("--level", default="easy")
parser.add_argument("--observation", default="teacher-v1")
parser.add_argument("--seed", type=int, default=1)
args = parser.parse_args()
torch.manual_seed(args.seed)
torch.set_num_threads(2)
start = time.time()

env = dodgebench.VecEnv(args.envs, scenarios=[args.level], observation=args.observation,
                        seed=args.seed, threads=2)
obs, _ = env.reset()
N, D = env.num_envs, env.single_observation_space.shape[0]
gamma, lam, clip, epochs, batch = 0.99, 0.95, 0.2, 4, 1024


class Normaliser(torch.nn.Module):
    """Running mean and variance of the observations (updated from each rollout)."""

    def __init__(self, size):
        super().__init__()
        self.register_buffer("mean", torch.zeros(size))
        self.register_buffer("var", torch.ones(size))
        self.register_buffer("count", torch.tensor(1e-4))

    def update(self, x):
        m, v, n = x.mean(0), x.var(0, unbiased=False), x.shape[0]
        total = self.count + n
        delta = m - self.mean
        self.mean += delta * n / total
        self.var = (self.var * self.count + v * n + delta ** 2 * self.count * n / total) / total
        self.count = total

    def forward(self, x):
        return torch.clamp((x - self.mean) / torch.sqrt(self.var + 1e-8), -10.0, 10.0)


def mlp(outputs):
    return torch.nn.Sequential(torch.nn.Linear(D, 128), torch.nn.Tanh(), torch.nn.Linear(128, 128),
                               torch.nn.Tanh(), torch.nn.Linear(128, outputs))


norm, actor, critic = Normaliser(D), mlp(4), mlp(1)
log_std = torch.nn.Parameter(torch.full((4,), -0.5))
params = list(actor.parameters()) + list(critic.parameters()) + [log_std]
optimiser = torch.optim.Adam(params, lr=3e-4)


def value(x):
    return critic(norm(x)).squeeze(-1)


steps, iteration, finished, successes = 0, 0, [], []
while time.time() - start < 60 * args.minutes:
    O = torch.zeros(args.horizon, N, D)
    A = torch.zeros(args.horizon, N, 4)
    LP = torch.zeros(args.horizon, N)
    R = torch.zeros(args.horizon, N)
    DONE = torch.zeros(args.horizon, N)
    for t in range(args.horizon):
        o = torch.from_numpy(np.array(obs))
        with torch.no_grad():
            dist = torch.distributions.Normal(actor(norm(o)), log_std.exp())
            a = dist.sample()
        obs, reward, terminated, truncated, info = env.step(a.numpy())
        r = torch.from_numpy(np.array(reward))
        if truncated.any():  # bootstrap from the state the time limit cut
            cut = torch.from_numpy(np.array(truncated))
            with torch.no_grad():
                v_cut = value(torch.from_numpy(np.array(info["final_observation"])))
            r = r + gamma * v_cut * cut
        O[t], A[t], LP[t], R[t] = o, a, dist.log_prob(a).sum(-1), r
        DONE[t] = torch.from_numpy(np.array(terminated | truncated)).float()
        ended = info["_final_observation"]
        finished += list(ended[ended])
        successes += list(info["success"][ended])
    steps += args.horizon * N
    norm.update(O.reshape(-1, D))
    with torch.no_grad():
        V = value(O.reshape(-1, D)).reshape(args.horizon, N)
        v_next = value(torch.from_numpy(np.array(obs)))
        adv = torch.zeros(args.horizon, N)
        gae = torch.zeros(N)
        for t in reversed(range(args.horizon)):
            nxt = v_next if t == args.horizon - 1 else V[t + 1]
            delta = R[t] + gamma * nxt * (1 - DONE[t]) - V[t]
            gae = delta + gamma * lam * (1 - DONE[t]) * gae
            adv[t] = gae
        ret = adv + V
    o, a, lp, adv, ret = (x.reshape(args.horizon * N, *x.shape[2:]) for x in (O, A, LP, adv, ret))
    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
    for _ in range(epochs):
        for idx in torch.randperm(len(o)).split(batch):
            dist = torch.distributions.Normal(actor(norm(o[idx])), log_std.exp())
            ratio = (dist.log_prob(a[idx]).sum(-1) - lp[idx]).exp()
            policy_loss = -torch.min(ratio * adv[idx],
                                     torch.clamp(ratio, 1 - clip, 1 + clip) * adv[idx]).mean()
            value_loss = ((value(o[idx]) - ret[idx]) ** 2).mean()
            optimiser.zero_grad()
            (policy_loss + 0.5 * value_loss).backward()
            torch.nn.utils.clip_grad_norm_(params, 0.5)
            optimiser.step()
    iteration += 1
    if iteration % 10 == 0:
        rate = 100 * np.mean(successes) if successes else 0.0
        print(f"{steps} steps, {time.time() - start:.0f} s: {len(finished)} episodes ended, "
              f"{rate:.0f} % at the goal", flush=True)
        finished, successes = [], []


class Exported(torch.nn.Module):
    """Observation -> the mean action, clipped to [-1, 1] -> the command (thrust, body rates)."""

    def __init__(self, scales):
        super().__init__()
        self.norm, self.actor = norm, actor
        self.hover = float(scales["thrust_hover"])
        self.thrust_scale = float(scales["thrust_scale"])
        self.register_buffer("rate_scale", torch.tensor(scales["rate_scale"], dtype=torch.float32))

    def forward(self, obs):
        a = torch.clamp(self.actor(self.norm(obs.float())), -1.0, 1.0)
        thrust = torch.clamp(self.hover + a[:, 0:1] * self.thrust_scale, min=0.0)
        return torch.cat([thrust, a[:, 1:4] * self.rate_scale], dim=1)


dodgebench.save_policy(Exported(env.ctbr_scales()).eval(), args.out, observation=args.observation,
                       name="PPO from Python")
rows = dodgebench.evaluate(args.out, suites=["dodgedrone-easy"], threads=2)
rate = sum(r["success"] == "1" for r in rows) / len(rows)
print(f"wrote {args.out}: {steps} steps in {time.time() - start:.0f} s; on dodgedrone-easy "
      f"{100 * rate:.0f} % of {len(rows)}", flush=True)
