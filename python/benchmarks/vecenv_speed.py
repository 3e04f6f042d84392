"""Environment steps per second through the Python module, on the configuration of
perf_training's BM_VecEnvStep64DodgeDroneV1 (64 environments, dodgedrone-v1, the easy level in
the open field, random ctbr actions, 2 threads), so the two give the Python overhead:
    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/vecenv_speed.py
    build/bin/perf_training --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
Prints the median of 5 runs of 1000 steps each."""

import statistics
import time

import numpy as np

import dodgebench

env = dodgebench.VecEnv(64, scenarios=["easy"], observation="dodgedrone-v1", threads=2, seed=1,
                        scenarios_per_level=50)
env.reset()
rng = np.random.default_rng(0)
rates = []
for run in range(5):
    actions = [rng.uniform(-1, 1, (64, 4)).astype(np.float32) for _ in range(1000)]
    begin = time.perf_counter()
    for a in actions:
        env.step(a)
    rates.append(64 * len(actions) / (time.perf_counter() - begin))
    print(f"run {run + 1}: {rates[-1]:.0f} env steps/s")
print(f"median: {statistics.median(rates):.0f} env steps/s (64 envs, dodgedrone-v1, easy, 2 threads)")
