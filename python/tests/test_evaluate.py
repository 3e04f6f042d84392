"""evaluate() and save_policy() against the command-line tool and the loader."""

import os
import subprocess
import sys

import numpy as np
import pytest

import dodgebench

TOOL = os.environ.get("DODGEBENCH_BIN", "build/bin/dodgebench")


def rows_of(path):
    with open(path) as f:
        return [line for line in f if not line.startswith("#")]


def test_evaluate_gives_the_rows_of_dodgebench_run(tmp_path):
    rows = dodgebench.evaluate("builtin:straight", suites=["dodgedrone-easy"], threads=2,
                               out=str(tmp_path / "py"))
    subprocess.run([TOOL, "run", "--policy", "builtin:straight", "--suite", "dodgedrone-easy",
                    "--threads", "1", "--quiet", "--out", str(tmp_path / "cli")], check=True,
                   stdout=subprocess.DEVNULL)
    for name in ("episodes.csv", "summary.csv"):
        assert rows_of(tmp_path / "py" / name) == rows_of(tmp_path / "cli" / name), name
    assert len(rows) == 100 and rows[0]["policy"] == "builtin:straight"
    assert {r["suite"] for r in rows} == {"dodgedrone-easy"}


def test_a_python_callable_is_scored_with_its_reset():
    class Hover:
        resets = 0

        def reset(self):
            Hover.resets += 1

        def __call__(self, obs):
            assert obs.shape == (1, 3) and obs.dtype == np.float64
            return np.array([9.80665, 0.0, 0.0, 0.0])

    rows = dodgebench.evaluate(Hover(), suites=["dodgedrone-easy"], observation=[
        {"component": "position"}], name="hover")
    assert len(rows) == 100 and Hover.resets == 100
    assert {r["policy"] for r in rows} == {"python:hover"}
    assert not any(r["success"] == "1" for r in rows)  # hovering never reaches the goal
    with pytest.raises(ValueError, match="suite 'nowhere'"):
        dodgebench.evaluate("builtin:straight", suites=["nowhere"])


def test_save_policy_round_trip_and_the_loaders_messages(tmp_path):
    torch = pytest.importorskip("torch")

    class Mlp(torch.nn.Module):
        def __init__(self, inputs):
            super().__init__()
            self.net = torch.nn.Linear(inputs, 4)

        def forward(self, obs):
            return self.net(obs) * 0.0 + torch.tensor([9.80665, 0.0, 0.0, 0.0])

    layout = [{"component": "position"}, {"component": "velocity", "frame": "world"}]
    path = str(tmp_path / "mlp.pt")
    description = dodgebench.save_policy(Mlp(6), path, observation=layout, name="mlp")
    assert "position p_WB" in description
    rows = dodgebench.evaluate(path, suites=["dodgedrone-easy"])
    assert len(rows) == 100 and rows[0]["policy"] == path
    with pytest.raises(ValueError, match="does not accept the observation its metadata declares"):
        dodgebench.save_policy(Mlp(7), str(tmp_path / "bad.pt"), observation=layout, name="bad")
    with pytest.raises(ValueError, match="expected a preset name or a list of components"):
        dodgebench.save_policy(Mlp(6), str(tmp_path / "bad2.pt"), observation={"x": 1},
                               name="bad")


def test_a_recorded_episode_replays_bit_for_bit_in_a_vecenv(tmp_path):
    """The commands a `dodgebench run --record` episode applied, fed to a VecEnv on the same
    suite scenario, give the recorded states bit for bit: the same episode code."""
    env = dodgebench.VecEnv(1, scenarios=["suite:dodgedrone-easy"], observation="dodgedrone-v1",
                            action_delay_steps=0, seed=4)
    _, info = env.reset()
    name = info["scenario"][0]
    subprocess.run([TOOL, "run", "--policy", "builtin:straight", "--suite", "dodgedrone-easy",
                    "--threads", "2", "--quiet", "--record", "--out", str(tmp_path)], check=True,
                   stdout=subprocess.DEVNULL)
    episodes = {r["scenario"]: r for r in
                __import__("csv").DictReader(rows_of(tmp_path / "episodes.csv"))}
    row = episodes[name]
    recording = tmp_path / "recordings" / "builtin_straight" / "dodgedrone-easy" / (
        row["scenario_index"] + "_0.csv")
    lines = rows_of(recording)
    columns = lines[0].strip().split(",")
    steps = [dict(zip(columns, (float(v) for v in line.strip().split(",")))) for line in lines[1:]]
    assert len(steps) > 20
    state_names = ["px", "py", "pz", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz"]
    for k, step in enumerate(steps):
        command = np.array([[step["thrust_cmd"], step["wx_cmd"], step["wy_cmd"], step["wz_cmd"]]])
        _, _, terminated, truncated, info = env.step_commands(command)
        if k + 1 < len(steps):
            assert not (terminated[0] or truncated[0]), k
            state = env.states()[0]
            recorded = np.array([step[c] for c in state_names])
            assert np.array_equal(state[:13], recorded), (k, state[:13] - recorded)
    assert terminated[0] or truncated[0]
    assert info["end"][0] == row["end_reason"]


def test_the_submit_example_exports_and_scores(tmp_path):
    pytest.importorskip("torch")
    script = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python", "submit.py")
    out = subprocess.run(
        [sys.executable, script, "--out", str(tmp_path / "f.pt"), "--run",
         str(tmp_path / "run")], check=True, capture_output=True, text=True).stdout
    reached = int(out.split(" of 100 episodes reached the goal")[0].split()[-1])
    assert reached >= 20, out  # the C example plug-in's law: 35 of 100
    assert (tmp_path / "run" / "summary.csv").exists()


def test_libtorch_is_opened_only_for_a_torchscript_policy():
    # In a fresh interpreter: importing the module leaves LibTorch unloaded; loading an archive
    # opens LibTorch's module from the build (or from the installed package).
    teacher = os.path.join(os.path.dirname(__file__), "..", "..", "assets", "policies",
                           "teacher.pt")
    script = (
        "import dodgebench\n"
        "def loaded(name):\n"
        "    return any(name in line for line in open('/proc/self/maps'))\n"
        "assert not loaded('libtorch'), 'LibTorch is loaded at import'\n"
        f"dodgebench._core.check_policy({teacher!r}, 'dodgedrone')\n"
        "assert loaded('libdodgebench_torch.so') and loaded('libtorch')\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
