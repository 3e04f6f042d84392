"""dodgebench for Python: the benchmark's training environment, stepped by its own C++ episode
code (the same EpisodeStepper as `dodgebench run`), with the experts' labels.

    import dodgebench
    env = dodgebench.VecEnv(64, scenarios=["easy"], observation="teacher-v1", seed=1)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(actions)   # actions: (64, 4) in [-1, 1]

The arrays returned are read-only NumPy views over the environment's buffers: the next step
overwrites them, so copy what you keep (np.array(obs)).
"""

import json

import numpy as np

from . import _dodgebench as _core

__all__ = ["VecEnv", "Space", "EPISODE_ENDS", "evaluate", "save_policy"]

# How an episode ends, as dodgebench's results files name it (episodes.csv's `end` column).
EPISODE_ENDS = tuple(_core.episode_ends())


class Space:
    """A box (shape, dtype, low, high) or, for the `candidates` action, a discrete choice of n."""

    def __init__(self, shape, low, high, dtype=np.float32, n=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self.n = n

    def __repr__(self):
        if self.n is not None:
            return f"Space(discrete, n={self.n}, shape={self.shape})"
        return f"Space(shape={self.shape}, dtype={self.dtype}, low={self.low.min()}, high={self.high.max()})"


def _level(entry):
    if isinstance(entry, str):
        return {"level": entry, "environment": "none"}
    if isinstance(entry, (tuple, list)) and 2 <= len(entry) <= 3:
        level = {"level": entry[0], "environment": entry[1]}
        if len(entry) == 3:
            level["weight"] = entry[2]
        return level
    raise ValueError(
        f"scenarios: expected a level name ('easy', 'medium', 'hard' or a level file) or a "
        f"(level, environment[, weight]) pair, found {entry!r}")


class VecEnv:
    """`num_envs` training episodes stepped together on C++ threads (the GIL is released while
    they step), with vectorised Gymnasium semantics: ended episodes restart at once.

    scenarios: training levels with their environments, drawn from training seeds (a list of
        'easy' | 'medium' | 'hard' | a level file, or (level, environment[, weight]) pairs), or
        'suite:NAME' for the scenarios of a suite (each with its own start; for evaluation and
        replays: never train on a test suite).
    observation: a preset ('teacher-v1', 'student-v1', 'dodgedrone-v1') or a component list
        (as a policy's metadata gives it).
    action: 'ctbr' (collective thrust and body rates in [-1, 1]^4), 'velocity', 'candidates',
        or the `environment.action` mapping of a training configuration.
    reward: the `environment.reward` mapping (docs/training.md); None for the default.
    collision: 'swept' (the only mode training environments check).
    """

    def __init__(self, num_envs=64, scenarios=("easy",), observation="teacher-v1", action="ctbr",
                 reward=None, collision="swept", seed=1, threads=2, scenarios_per_level=200,
                 action_delay_steps=1, vehicle="dodgedrone"):
        if collision != "swept":
            raise ValueError(
                f"collision: training environments check contact continuously ('swept'); found "
                f"{collision!r} ('point' and 'body' are for dodgebench run and evaluation)")
        if isinstance(scenarios, str):
            scenarios = [scenarios]
        config = {
            "num_envs": num_envs,
            "threads": threads,
            "seed": seed,
            "observation": observation,
            "scenarios_per_level": scenarios_per_level,
            "action_delay_steps": action_delay_steps,
            "curriculum": [{"levels": [_level(s) for s in scenarios]}],
            "action": {"mode": action} if isinstance(action, str) else action,
        }
        if reward is not None:
            config["reward"] = reward
        self._core = _core.Environment(json.dumps(config), vehicle)
        self._started = False
        self.num_envs = self._core.num_envs
        self.single_observation_space = Space((self._core.obs_size,), -np.inf, np.inf)
        self.observation_space = Space((self.num_envs, self._core.obs_size), -np.inf, np.inf)
        if self._core.action_mode == "candidates":
            self.single_action_space = Space((), 0, self._core.candidates - 1, np.int64,
                                             n=self._core.candidates)
            self.action_space = Space((self.num_envs,), 0, self._core.candidates - 1, np.int64,
                                      n=self._core.candidates)
        else:
            self.single_action_space = Space((self._core.action_size,), -1.0, 1.0)
            self.action_space = Space((self.num_envs, self._core.action_size), -1.0, 1.0)

    def describe_observation(self):
        """What each observation value is, one line per index range (as `policy-info` prints)."""
        return self._core.describe()

    def ctbr_scales(self):
        """How a ctbr action a in [-1, 1]^4 becomes a command: collective thrust
        max(0, thrust_hover + a0 * thrust_scale) (m/s^2) and body rates a1..3 * rate_scale
        (rad/s). An exported policy emits the command, so it applies this map itself."""
        return self._core.ctbr_scales()

    def reset(self, seed=None):
        """New episodes in every environment. With `seed`, the same seed gives the same
        episodes; the first reset without a seed keeps the episodes the environment started
        with (those of its constructor's seed)."""
        if seed is not None or self._started:
            self._core.reset(seed)
        self._started = True
        return self._core.observations(), self._info(reset=True)

    def step(self, actions):
        """actions: (num_envs, action size) float32 (clipped to [-1, 1]); for the `candidates`
        action, (num_envs,) indices. Returns (obs, reward, terminated, truncated, info)."""
        self._core.step(np.asarray(actions, dtype=np.float32))
        return self._stepped()

    def step_commands(self, commands):
        """As step(), with each environment's command given as is: (num_envs, 4) float64,
        collective thrust (m/s^2) and body rates (rad/s), through the episode's action delay but
        not the action map (for replaying a recording's commands exactly)."""
        self._core.step_commands(np.asarray(commands, dtype=np.float64))
        return self._stepped()

    def _stepped(self):
        self._started = True
        terminated = self._core.terminated().view(np.bool_)
        truncated = self._core.truncated().view(np.bool_)
        return (self._core.observations(), self._core.rewards(), terminated, truncated,
                self._info())

    def states(self):
        """Each environment's drone state, (num_envs, 17) float64: p_WB (3), q_WB as w, x, y, z
        (4), v_WB (3), w_WB_B (3), the motor speeds (4); a read-only view."""
        return self._core.states()

    def expert_actions(self, expert):
        """The expert's action for every environment's current state ('builtin:reactive',
        'builtin:lookahead:...', or any policy `dodgebench run` takes), in this environment's
        action space: DAgger labels. The expert keeps its per-episode state across steps."""
        return self._core.expert_actions(expert)

    def scenarios(self):
        """The name of the scenario each environment flies now."""
        return np.array(self._core.scenario_names(), dtype=object)

    def _info(self, reset=False):
        codes = self._core.end_codes()
        done = codes >= 0
        end = np.full(self.num_envs, "", dtype=object)
        contact = np.full(self.num_envs, "", dtype=object)
        if done.any():  # strings only for the episodes that ended (most steps: none)
            names = self._core.contact_objects()
            for i in np.flatnonzero(done):
                end[i] = EPISODE_ENDS[codes[i]]
                contact[i] = names[i]
        info = {
            "end": end,
            "success": self._core.successes().view(np.bool_),
            "progress": self._core.progress(),
            "contact_object": contact,
            "final_observation": self._core.final_observations(),
            "_final_observation": done,  # all false after a reset (it clears the end codes)
        }
        if reset:
            info["scenario"] = self.scenarios()
        return info


def evaluate(policy, suites=("dodgedrone-easy",), collision="swept", episodes_per_scenario=1,
             threads=2, seed=0, out=None, vehicle="dodgedrone", observation="dodgedrone-v1",
             name=None, progress=False, resume=False):
    """Scores `policy` as `dodgebench run` does and returns the rows of its episodes.csv, as
    dicts of strings (the file's columns). `policy` is an archive path, a built-in
    ('builtin:reactive') or 'plugin:LIB.so', whose rows equal `dodgebench run`'s; or a Python
    callable taking a (1, D) float64 observation of `observation` and returning the command
    (collective thrust m/s^2, body rates rad/s), with a `reset()` called at each episode start
    if it has one (its episodes run one at a time). The run folder is written to `out` (a
    temporary folder, removed afterwards, when None); `resume=True` continues an interrupted
    run there (the tool's --resume)."""
    import csv
    import os
    import tempfile

    if isinstance(suites, str):
        suites = [suites]
    layout = observation if isinstance(observation, str) else json.dumps(observation)
    label = name or getattr(policy, "__name__", type(policy).__name__)
    with tempfile.TemporaryDirectory(prefix="dodgebench-evaluate-") as tmp:
        folder = out or os.path.join(tmp, "run")
        _core.evaluate(policy, list(suites), collision,
                       episodes_per_scenario, threads, seed, folder, vehicle, label, layout,
                       progress, resume)
        with open(os.path.join(folder, "episodes.csv"), newline="") as f:
            lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines))


def save_policy(module, path, observation, name, recurrent=False, control_hz=50,
                action_delay_steps=1, state_shapes=None, vehicle="dodgedrone", **metadata):
    """Writes `module` (a torch.nn.Module, scripted here unless it already is) as a
    dodgebench-policy/1 archive and loads it back with the benchmark's own loader, so a wrong
    layout, size or output shape raises ValueError with the loader's message before you submit.
    Returns the layout's description, one line per observation index range."""
    import torch

    meta = {"format": "dodgebench-policy/1", "name": name, "action": "ctbr",
            "control_hz": control_hz, "recurrent": recurrent,
            "action_delay_steps": action_delay_steps, "observation": observation}
    if state_shapes is not None:
        meta["state_shapes"] = state_shapes
    meta.update(metadata)
    scripted = module if isinstance(module, torch.jit.ScriptModule) else torch.jit.script(module)
    torch.jit.save(scripted, path, _extra_files={"dodgebench.json": json.dumps(meta)})
    return _core.check_policy(path, vehicle)
