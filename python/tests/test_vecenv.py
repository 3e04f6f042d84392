"""The Python module against the C++ environment it wraps: shapes and bounds, reset and
auto-reset, determinism over thread counts, bad input, expert labels. Run by ctest
(Python.VecEnv) with PYTHONPATH=build/python."""

import numpy as np
import pytest

import dodgebench

SMALL = dict(scenarios=["easy"], observation="dodgedrone-v1", scenarios_per_level=3)


def hover_actions(env):
    return np.zeros(env.action_space.shape, np.float32)


def test_spaces_shapes_and_dtypes():
    env = dodgebench.VecEnv(4, **SMALL)
    obs, info = env.reset()
    assert obs.shape == (4, 55) and obs.dtype == np.float32
    assert env.single_observation_space.shape == (55,)
    assert env.action_space.shape == (4, 4)
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    obs, reward, terminated, truncated, info = env.step(hover_actions(env))
    assert reward.shape == (4,) and reward.dtype == np.float32
    assert terminated.dtype == np.bool_ and truncated.dtype == np.bool_
    assert info["final_observation"].shape == (4, 55)
    assert set(info) >= {"end", "success", "progress", "contact_object", "_final_observation"}
    # Views over the C++ buffers: read-only, and the next step writes into them.
    assert not obs.flags.writeable
    before = np.array(obs)
    env.step(hover_actions(env))
    assert not np.array_equal(before, obs)
    # The goal velocity of dodgedrone-v1 comes first in every row (3, 0, 0).
    assert np.all(obs[:, :3] == np.array([3, 0, 0], np.float32))


def test_candidates_action_is_discrete():
    env = dodgebench.VecEnv(2, action="candidates", **SMALL)
    assert env.action_space.n == 135 and env.single_action_space.shape == ()
    env.reset()
    env.step(np.zeros(2))


def test_auto_reset_reports_the_end_and_the_final_observation():
    env = dodgebench.VecEnv(3, **SMALL)
    env.reset()
    # Full thrust up: every episode leaves the bounds through the ceiling.
    up = np.tile(np.array([1, 0, 0, 0], np.float32), (3, 1))
    for _ in range(400):
        obs, reward, terminated, truncated, info = env.step(up)
        if info["_final_observation"].any():
            break
    ended = info["_final_observation"]
    assert ended.any()
    assert np.all(terminated[ended]) and not np.any(truncated[ended])
    assert set(info["end"][ended]) == {"out_of_bounds"}
    assert np.all(info["end"][~ended] == "")
    # The final observation is the one of the state that left, not the new episode's first.
    final = info["final_observation"][ended]
    assert not np.array_equal(final, obs[ended])


def test_the_same_seed_gives_the_same_bytes_at_any_thread_count():
    def roll(threads, seed):
        env = dodgebench.VecEnv(6, threads=threads, seed=seed, **SMALL)
        obs, _ = env.reset()
        rng = np.random.default_rng(0)
        out = [np.array(obs)]
        for _ in range(60):
            a = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
            obs, reward, *_ = env.step(a)
            out += [np.array(obs), np.array(reward)]
        return np.concatenate([x.ravel() for x in out]).tobytes()

    one = roll(1, 5)
    assert roll(2, 5) == one
    assert roll(1, 6) != one


def test_reset_with_a_seed_replays_and_without_goes_on():
    env = dodgebench.VecEnv(2, seed=3, **SMALL)
    first, _ = env.reset()
    first = np.array(first)
    again, _ = env.reset(seed=3)
    assert np.array_equal(first, again)
    other, _ = env.reset()  # new episodes, from where the generators were
    assert other.shape == first.shape


def test_bad_input_raises_value_error_with_the_tools_message():
    env = dodgebench.VecEnv(2, **SMALL)
    env.reset()
    with pytest.raises(ValueError, match=r"actions: expected shape \(2, 4\), found \(3, 4\)"):
        env.step(np.zeros((3, 4), np.float32))
    bad = np.zeros((2, 4), np.float32)
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match=r"actions\[1, 2\]: expected a finite number"):
        env.step(bad)
    with pytest.raises(ValueError, match="level 'nightmare': expected easy, medium, hard"):
        dodgebench.VecEnv(2, scenarios=["nightmare"], scenarios_per_level=1)
    with pytest.raises(ValueError, match="observation preset 'teacher-v9'"):
        dodgebench.VecEnv(2, scenarios=["easy"], observation="teacher-v9", scenarios_per_level=1)
    with pytest.raises(ValueError, match="collision"):
        dodgebench.VecEnv(2, collision="point", **SMALL)


def test_expert_actions_follow_the_expert():
    env = dodgebench.VecEnv(4, **SMALL)
    env.reset()
    labels = env.expert_actions("builtin:reactive")
    assert labels.shape == (4, 4) and labels.dtype == np.float32
    assert np.all(np.abs(labels) <= 1)
    # Flying the expert's own labels (DAgger's first round) reaches the goal in the easy level.
    successes = 0
    for _ in range(1500):
        obs, reward, terminated, truncated, info = env.step(env.expert_actions("builtin:reactive"))
        successes += int(np.sum(info["success"]))
    assert successes >= 2
    with pytest.raises(ValueError, match="unknown built-in"):
        env.expert_actions("builtin:oracle")
