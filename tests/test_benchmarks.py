"""Smoke tests of the benchmark suite (benchmarks/): every code path runs with tiny N and
one repeat, so the suite cannot rot. Nothing here asserts a timing."""

from __future__ import annotations

import importlib.util
import json

import numpy as np
import pytest

from benchmarks import criterion, peers, plot, run
from benchmarks.ours import normalized_to_rad_s, our_cases


def _has(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


TINY = ["--repeats", "1", "--min-time", "0.001", "--threads", "1", "--substeps", "1"]


def test_run_end_to_end_without_peers(tmp_path):
    argv = [
        *TINY,
        "--ns",
        "1",
        "9",
        "--peers",
        "--memory-n",
        "64",
        "--memory-ns",
        "9",
        "--train-ns",
        "2",
        "--train-iters",
        "1",
        "--train-n-steps",
        "8",
        "--out",
        str(tmp_path),
    ]
    if not _has("stable_baselines3"):
        argv.append("--no-train")
    result = run.main(argv)
    saved = json.loads((tmp_path / "results.json").read_text())
    assert saved["config"]["ns"] == [1, 9]
    assert (tmp_path / "steps_per_second.png").stat().st_size > 0
    for key in ("machine", "versions", "load_start", "load_end", "memory", "targets"):
        assert key in saved
    assert len(saved["load_start"]) == 3
    sims = {r["sim"] for r in result["steps"]} | {s["sim"] for s in result["skipped"]}
    assert {"quad_gym Sim", "quad_gym VectorEnv", "quad_gym SB3 VecEnv"} <= sims
    for r in result["steps"]:
        assert r["env_steps_per_s"] > 0
        assert r["physics_steps_per_s"] == pytest.approx(r["env_steps_per_s"] * r["substeps"])
        assert len(r["repeat_times_s"]) == 1
    state = saved["memory"]["state"]
    assert state["state_array_bytes"] == 64 * 22 * 8, state
    if _has("stable_baselines3"):
        assert saved["training"] and saved["training"][0]["frames_per_iteration"] == 16


def test_our_cases_run_with_five_substeps():
    for name, build in our_cases(3, 1, 5):
        try:
            case = build()
        except (AttributeError, ImportError) as e:  # entry point not built yet
            pytest.skip(f"{name}: {e}")
        assert case.sim == name and case.substeps == 5
        assert case.run(3) >= 0.0
        case.close()


def test_normalized_actions_map_like_the_envs():
    w = normalized_to_rad_s(np.array([[0.0, -1.0, 1.0, 0.5]]), hover=400.0, w_max=1000.0)
    np.testing.assert_allclose(w, [[400.0, -0.0, 1000.0, -700.0]])


def test_random_action_pool_shape_and_bounds():
    a = peers.random_actions(np.random.default_rng(0), 5, -1.0, 1.0, np.float32)
    assert a.ndim == 3 and a.shape[1:] == (5, 4) and a.dtype == np.float32
    assert np.all(np.abs(a) <= 1.0)


def test_missing_peer_is_reported_not_raised():
    with pytest.raises(peers.NotInstalled, match="no_such_simulator"):
        peers._import("no_such_simulator")
    # N = 3 is no l2f batch size, so l2f is skipped whether or not it is installed.
    skipped: list[dict] = []
    assert run.build_group(["l2f"], 3, [1], 1, skipped) == []
    assert len(skipped) == 1 and skipped[0]["reason"]


@pytest.mark.skipif(not _has("l2f"), reason="l2f not installed (pip install .[bench])")
def test_l2f_cases_smoke():
    for name, build in peers.l2f_cases(1, 1, 1):
        case = build()
        assert case.sim == name
        assert case.run(3) >= 0.0
    with pytest.raises(peers.Unsupported, match="one physics step"):
        peers.l2f_cases(1, 1, 5)
    with pytest.raises(peers.Unsupported, match="compile-time batch sizes"):
        peers.l2f_cases(3, 1, 1)


@pytest.mark.slow
@pytest.mark.skipif(not _has("crazyflow"), reason="crazyflow not installed (pip install .[bench])")
def test_crazyflow_cases_smoke():
    cores = peers._cores()
    try:
        cases = peers.crazyflow_cases(2, cores, 1)
    except peers.NotInstalled as e:  # e.g. scipy was imported before crazyflow set its flag
        pytest.skip(str(e))
    for _, build in cases:
        case = build()
        assert case.run(2) >= 0.0
        case.close()
    if cores != 1:
        with pytest.raises(peers.Unsupported, match="thread pool"):
            peers.crazyflow_cases(2, 1, 1)


def _row(sim, n, threads, substeps, rate):
    return {
        "sim": sim,
        "entry": "env",
        "n": n,
        "threads": threads,
        "substeps": substeps,
        "env_steps_per_s": rate,
        "physics_steps_per_s": rate * substeps,
        "us_per_control_step": 1e6 * n / rate,
        "steps_per_repeat": 10,
        "repeat_times_s": [10 * n / rate] * 2,
    }


def test_ratios_targets_tables_and_plot_from_synthetic_rows(tmp_path):
    rows = [
        _row(sim, n, t, 1, rate * t)
        for sim, rate in (
            ("quad_gym VectorEnv", 2e6),
            ("l2f vector env", 1e5),
            ("quad_gym Sim", 1e8),
        )
        for n in (1, 4096)
        for t in (1, 2)
    ]
    result = {
        "steps": rows,
        "skipped": [{"sim": "crazyflow", "n": 1, "threads": 1, "substeps": 1, "reason": "x"}],
        "training": [],
        "memory": {"state": {"n": 10, "peak_rss_delta_bytes": 100, "rss_delta_bytes": 90}},
        "criterion": {
            "rows": [{"integrator": "euler", "threads": 2, "n": 4096, "physics_steps_per_s": 2e8}]
        },
    }
    result["ratios"] = run.compute_ratios(rows)
    ratio = next(r for r in result["ratios"] if r["n"] == 4096 and r["threads"] == 1)
    assert ratio["ratio"] == pytest.approx(20.0)
    result["targets"] = run.compute_targets(result)
    by_name = {t["target"]: t for t in result["targets"]}
    assert any(t["met"] is True and "10x" in k for k, t in by_name.items())
    assert any("criterion" in k and t["met"] for k, t in by_name.items())
    assert any(
        "thread scaling" in k and t["value"] == pytest.approx(2.0) for k, t in by_name.items()
    )
    text = run.tables(result)
    assert "quad_gym VectorEnv" in text and "targets" in text and "skipped" in text
    assert plot.plot(result, tmp_path / "p.png").stat().st_size > 0


def test_criterion_parse_and_markdown(tmp_path):
    d = tmp_path / "target" / "criterion" / "physics_euler" / "2t" / "64" / "new"
    d.mkdir(parents=True)
    meta = {
        "group_id": "physics/euler",
        "function_id": "2t",
        "value_str": "64",
        "throughput": {"Elements": 640},
    }
    (d / "benchmark.json").write_text(json.dumps(meta))
    est = {
        "median": {
            "point_estimate": 6400.0,
            "confidence_interval": {"lower_bound": 6000.0, "upper_bound": 7000.0},
        }
    }
    (d / "estimates.json").write_text(json.dumps(est))
    rows = criterion.parse(tmp_path)
    assert rows[0]["physics_steps_per_s"] == pytest.approx(1e8)
    assert rows[0]["substeps"] == 10
    md = criterion.markdown(rows, [0.1, 0.2, 0.3], "test cpu")
    assert "| euler | 2 | 100.0 M/s |" in md


def test_the_default_thread_setting_comes_first_and_passes_no_num_threads(tmp_path, monkeypatch):
    assert run.DEFAULT_THREADS[0] == 0
    assert run.parse_args([]).threads[0] == 0
    import quad_gym

    seen = []
    real = quad_gym.Sim

    def spy(*args, **kwargs):
        seen.append("num_threads" in kwargs)
        return real(*args, **kwargs)

    monkeypatch.setattr(quad_gym, "Sim", spy)
    argv = ["--repeats", "1", "--min-time", "0.001", "--threads", "0", "1", "--substeps", "1"]
    argv += ["--ns", "2", "--peers", "--no-memory", "--no-train", "--no-plot"]
    result = run.main([*argv, "--out", str(tmp_path)])
    assert seen == [False, True], "the default case builds Sim without num_threads"
    threads = [r["threads"] for r in result["steps"] if r["sim"] == "quad_gym VectorEnv"]
    assert threads == [0, 1]
    assert "default threads" in run.tables(result)


def test_per_step_breakdown_runs_and_splits_native_from_python(tmp_path):
    from benchmarks import per_step

    result = per_step.main(["--repeats", "1", "--calls", "50", "--out", str(tmp_path)])
    for label in ("plain", "realism"):
        us = result[label]
        assert set(us) >= {"native VecCore.step", "VectorEnv.step", "gym.make Env.step"}
        assert all(v > 0 for v in us.values())
    assert (tmp_path / "per_step.json").is_file()
