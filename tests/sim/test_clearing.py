"""The clearing benchmark (paper Sec. VI / Table II): scenes, executor, protocol, and one
whole trial through the live service.

Real components only: real PyBullet worlds, the real ``multigrasp serve`` (conftest's
``server``: a model trained on the fixture shard), the real client over HTTP.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from multigrasp.gripper import load_gripper
from multigrasp.sim.clearing.protocol import (
    ATTEMPT_CAP,
    CLEARED,
    NO_REACHABLE,
    REPEATED_FAILURE,
    Rules,
    TrialProtocol,
    choose_reachable,
)
from multigrasp.sim.objects import load_split, make_instance

SPEC = load_gripper()


# ---- protocol: scripted sequences -----------------------------------------------------------
def test_three_identical_failures_in_a_row_stop_the_trial():
    proto = TrialProtocol()
    for _ in range(2):
        proto.record_attempt(4, "pincher", "not_lifted")
        assert proto.stop_reason(remaining_objects=5) is None
    proto.record_attempt(4, "pincher", "not_lifted")
    assert proto.stop_reason(remaining_objects=5) == REPEATED_FAILURE


@pytest.mark.parametrize(
    "third",
    [
        (4, "basic_power", "not_lifted"),
        (5, "pincher", "not_lifted"),
        (4, "pincher", "dropped_in_transit"),
        (4, "pincher", "success"),
    ],
)
def test_a_different_object_type_or_cause_breaks_the_streak(third):
    proto = TrialProtocol()
    proto.record_attempt(4, "pincher", "not_lifted")
    proto.record_attempt(4, "pincher", "not_lifted")
    proto.record_attempt(*third)
    assert proto.stop_reason(remaining_objects=5) is None
    # and the streak restarts: two more identical failures are not yet three in a row
    proto.record_attempt(4, "pincher", "not_lifted")
    proto.record_attempt(4, "pincher", "not_lifted")
    assert proto.stop_reason(remaining_objects=5) is None
    proto.record_attempt(4, "pincher", "not_lifted")
    assert proto.stop_reason(remaining_objects=5) == REPEATED_FAILURE


def test_three_successes_on_one_object_type_do_not_stop():
    proto = TrialProtocol()
    for _ in range(3):
        proto.record_attempt(1, "wide_power", "success")
    assert proto.stop_reason(remaining_objects=3) is None


def test_three_consecutive_planning_failures_stop_and_an_attempt_resets_the_count():
    proto = TrialProtocol()
    proto.record_no_reachable()
    proto.record_no_reachable()
    proto.record_attempt(0, "pincher", "success")
    proto.record_no_reachable()
    proto.record_no_reachable()
    assert proto.stop_reason(remaining_objects=2) is None
    proto.record_no_reachable()
    assert proto.stop_reason(remaining_objects=2) == NO_REACHABLE
    assert proto.planning_failures == 5


def test_clear_table_and_the_attempt_cap():
    proto = TrialProtocol(Rules(max_attempts=4))
    assert proto.stop_reason(remaining_objects=0) == CLEARED
    for i in range(4):
        proto.record_attempt(i, "pincher", "not_lifted")
    assert proto.stop_reason(remaining_objects=3) == ATTEMPT_CAP


def test_candidate_rounds_double_k_twice():
    assert Rules().candidate_rounds() == [400, 800, 1600]


def test_only_the_top_25_are_tried_for_reachability():
    grasps = list(range(30))
    checked = []

    def reach(g):
        checked.append(g)
        return (g == 27, "approach_collision")

    chosen, rejected = choose_reachable(grasps, reach, top_n=25)
    assert chosen is None and len(rejected) == 25 and checked == list(range(25))
    chosen, rejected = choose_reachable(grasps, lambda g: (g == 3, "pregrasp_collision"), top_n=25)
    assert chosen == 3 and rejected == ["pregrasp_collision"] * 3


# ---- scenes ------------------------------------------------------------------------------------
def test_same_seed_gives_the_same_scene_and_another_seed_another():
    from multigrasp.sim.clearing.scene import WORKSPACE, make_scene

    a = make_scene(11, n_large=1, n_pile=2)
    b = make_scene(11, n_large=1, n_pile=2)
    c = make_scene(12, n_large=1, n_pile=2)
    assert [o.object_id for o in a.objects] == [o.object_id for o in b.objects]
    np.testing.assert_allclose(a.positions, b.positions, atol=1e-9)
    np.testing.assert_allclose(a.quaternions, b.quaternions, atol=1e-9)
    assert [o.object_id for o in a.objects] != [o.object_id for o in c.objects] or not np.allclose(
        a.positions, c.positions, atol=1e-3
    )
    test = set(load_split()["test"])
    assert all(o.object_id in test for o in a.objects + c.objects)  # never a training object
    assert sorted(o.role for o in a.objects) == ["large", "pile", "pile"]
    assert all(o.size_class in ("small", "medium") for o in a.objects if o.role == "pile")
    # everything rests on the table inside the workspace
    assert np.all(a.positions[:, 2] > 0) and np.all(a.positions[:, 2] < 0.3)
    assert np.all(np.abs(a.positions[:, :2]) < WORKSPACE[1][:2])


def test_a_large_object_that_never_stays_upright_is_kept_toppled_not_lost():
    """Trial 8 of seed 0 (scene seed 679961800, 3 large + 10 pile): two large draws topple on
    every try. The last try must stay in the scene: it used to be removed and then listed
    anyway, and PyBullet's reuse of the removed id crashed the settle ("getBaseVelocity
    failed"), failing the trial for every system and stopping the clearing benchmark."""
    from multigrasp.sim.clearing.scene import UPRIGHT_TRIES, WORKSPACE, make_scene

    scene = make_scene(679961800, n_large=3, n_pile=10)
    assert scene.notes["large_swaps"] >= UPRIGHT_TRIES - 1  # the keep-toppled branch ran
    assert len(scene) == 13 and [o.role for o in scene.objects].count("large") == 3
    # one body per object: no two entries share a pose (a reused id would list one body twice)
    poses = np.round(np.hstack([scene.positions, scene.quaternions]), 6)
    assert len(np.unique(poses, axis=0)) == 13
    assert np.all(scene.positions[:, 2] > 0) and np.all(np.abs(scene.positions[:, :2]) < WORKSPACE[1][:2])


def test_a_scene_round_trips_through_json(tmp_path):
    from multigrasp.sim.clearing.scene import GENERATOR, ClearingScene, make_scene

    a = make_scene(3, n_large=0, n_pile=2)
    b = ClearingScene.from_json(json.loads(a.save(tmp_path / "s.json").read_text()))
    assert b.objects == a.objects
    np.testing.assert_array_equal(b.positions, a.positions)
    assert b.generator == a.generator == GENERATOR and b.digest() == a.digest()


def test_a_cached_scene_of_another_generator_version_is_made_again(tmp_path):
    """The seed 0 trial 3 scene of the issue-18 clearing table was cached before the
    toppled-large-object fix and reused after it, so the k = 1000 rerun (a fresh cache) started
    that trial from another table. A scene file written by another version of make_scene must
    not be reused."""
    from multigrasp.sim.clearing.runner import _scene
    from multigrasp.sim.clearing.scene import GENERATOR, ClearingScene, make_scene

    fresh = make_scene(5, n_large=0, n_pile=2)
    stale = ClearingScene(fresh.seed, fresh.objects, fresh.positions + 0.01, fresh.quaternions, generator=1)
    path = tmp_path / "scenes" / "scene-5-0L2P.json"
    stale.save(path)
    assert json.loads(path.read_text())["generator"] == 1
    assert stale.digest() != fresh.digest()
    got = _scene(tmp_path, 5, 0, 2)
    assert got.generator == GENERATOR and got.digest() == fresh.digest()
    assert ClearingScene.from_json(json.loads(path.read_text())).digest() == fresh.digest()  # rewritten
    assert _scene(tmp_path, 5, 0, 2).digest() == fresh.digest()  # ... and reused from now on


def test_the_benchmark_tables_are_shipped_with_their_digests_and_used_by_the_runner(tmp_path):
    """Settling a pile is chaotic: on another CPU the same seed can give another table. The 20
    tables bench/clear_table.py runs are shipped, each checked against the digest its manifest
    records, and the runner takes them before its own cache."""
    from multigrasp.sim.clearing.runner import _scene, trial_seed
    from multigrasp.sim.clearing.scene import (
        GENERATOR,
        SCENE_DIR,
        ClearingScene,
        scene_file_name,
        shipped_digest,
        shipped_scene,
    )

    manifest = json.loads((SCENE_DIR / "manifest.json").read_text())
    seeds = [trial_seed(s, t) for s in (0, 1) for t in range(10)]
    assert sorted(manifest["scenes"]) == sorted(scene_file_name(s, 3, 10) for s in seeds)
    test = set(load_split()["test"])
    for s in seeds:
        scene = shipped_scene(s, 3, 10)
        assert scene is not None and scene.generator == GENERATOR  # remade on a generator bump
        assert scene.digest() == shipped_digest(s, 3, 10) and scene.seed == s
        assert len(scene) == 13 and all(o.object_id in test for o in scene.objects)
        assert np.all(scene.positions[:, 2] > 0)
    assert shipped_scene(seeds[0], 3, 9) is None and shipped_scene(5, 0, 2) is None  # not shipped
    # the runner: the shipped table, not a cached one another machine settled differently
    other = shipped_scene(seeds[0], 3, 10)
    moved = ClearingScene(other.seed, other.objects, other.positions + 0.01, other.quaternions)
    moved.save(tmp_path / "scenes" / scene_file_name(seeds[0], 3, 10))
    assert _scene(tmp_path, seeds[0], 3, 10).digest() == shipped_digest(seeds[0], 3, 10)


def test_an_edited_shipped_scene_is_refused_naming_the_file(tmp_path):
    import shutil

    from multigrasp.sim.clearing.scene import SCENE_DIR, SceneFileError, scene_file_name, shipped_scene

    seed = next(iter(json.loads((SCENE_DIR / "manifest.json").read_text())["scenes"].values()))["seed"]
    name = scene_file_name(seed, 3, 10)
    shutil.copy(SCENE_DIR / "manifest.json", tmp_path / "manifest.json")
    data = json.loads((SCENE_DIR / name).read_text())
    data["positions"][0][0] += 1e-4  # a tenth of a millimetre: another table
    (tmp_path / name).write_text(json.dumps(data))
    with pytest.raises(SceneFileError, match=name):
        shipped_scene(seed, 3, 10, folder=tmp_path)
    (tmp_path / name).unlink()
    with pytest.raises(SceneFileError, match="cannot be read"):
        shipped_scene(seed, 3, 10, folder=tmp_path)


def test_a_resume_redoes_a_trial_run_on_another_table_than_the_shipped_one(tmp_path):
    from multigrasp.sim.clearing.runner import ClearConfig, _trial_path, load_done, trial_seed
    from multigrasp.sim.clearing.scene import GENERATOR, shipped_digest

    cfg = ClearConfig(urls={"5type": "http://x"}, out=str(tmp_path), systems=["5type"], trials=2)
    scene = {"generator": GENERATOR}
    for trial, digest in enumerate([shipped_digest(trial_seed(0, 0), 3, 10), "0123456789ab"]):
        record = {"fingerprint": cfg.fingerprint(), "scene": scene, "scene_digest": digest}
        path = _trial_path(cfg, "5type", trial)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(record))
    assert list(load_done(cfg)) == [("5type", 0)]


# ---- executor -----------------------------------------------------------------------------------
def _cube_world(size=0.08, mass=0.3):
    from multigrasp.sim.clearing.executor import ClearingWorld
    from multigrasp.sim.clearing.scene import ClearingScene, SceneObject

    inst = make_instance("cube", size, mass)
    obj = SceneObject("cube", "pile", "medium", inst.scale, mass, (0.4, 0.5, 0.9, 1.0))
    scene = ClearingScene(0, [obj], np.array([[0.0, 0.0, size / 2]]), np.array([[0.0, 0.0, 0.0, 1.0]]))
    return ClearingWorld(SPEC, scene, render=False)


TOP_DOWN = np.array([[1.0, 0, 0], [0, -1.0, 0], [0, 0, -1.0]])  # approach −z, closing along +x


def test_a_top_down_precision_grasp_removes_a_cube_and_an_air_grasp_does_not():
    world = _cube_world()
    try:
        t = SPEC.type_index("basic_precision")
        air = np.array([0.2, 0.2, 0.08])
        palm, pre = SPEC.palm_pose(air, TOP_DOWN, t), SPEC.pregrasp_pose(air, TOP_DOWN, t)
        assert world.reachable(palm, pre, t) == (True, "ok")
        miss = world.execute(palm, pre, t)
        assert (miss.outcome, miss.cause, miss.held, miss.touched) == ("failure", "missed", [], [])
        assert world.remaining() == [0]
        c = np.array([0.0, 0.0, 0.08])
        palm, pre = SPEC.palm_pose(c, TOP_DOWN, t), SPEC.pregrasp_pose(c, TOP_DOWN, t)
        hit = world.execute(palm, pre, t)
        assert (hit.outcome, hit.cause, hit.held, hit.touched) == ("success", "success", [0], [0])
        assert world.remaining() == []
    finally:
        world.close()


def test_reachability_rejects_approaches_from_below_and_through_objects():
    world = _cube_world()
    try:
        t = SPEC.type_index("pincher")
        up = TOP_DOWN @ np.diag([1.0, -1.0, -1.0])  # approach +z: from under the table
        c = np.array([0.0, 0.0, 0.0])
        assert world.reachable(SPEC.palm_pose(c, up, t), SPEC.pregrasp_pose(c, up, t), t) == (
            False,
            "from_below",
        )
        # palm pose inside the cube
        c = np.array([0.0, 0.0, 0.04 - SPEC.palm_offsets[t]])
        ok, why = world.reachable(SPEC.palm_pose(c, TOP_DOWN, t), SPEC.pregrasp_pose(c, TOP_DOWN, t), t)
        assert not ok and why == "approach_collision"
        # power grasps on a small object on the table: the long open fingers hit the table
        b = SPEC.type_index("basic_power")
        c = np.array([0.0, 0.0, 0.08])
        ok, why = world.reachable(SPEC.palm_pose(c, TOP_DOWN, b), SPEC.pregrasp_pose(c, TOP_DOWN, b), b)
        assert not ok
    finally:
        world.close()


def test_objects_knocked_out_of_the_workspace_go_back_near_where_they_left():
    world = _cube_world(size=0.05)
    try:
        b = world.bodies[0]
        world.p.resetBasePositionAndOrientation(b, [0.25, 0.1, 0.025], [0, 0, 0, 1])
        assert world.restore_workspace() == []  # still inside: nothing moves
        world.p.resetBasePositionAndOrientation(b, [0.6, 0.3, 0.025], [0, 0, 0, 1])  # knocked off
        assert world.restore_workspace() == [0]
        pos = world.position(0)
        lo, hi = world.workspace
        assert np.all(pos[:2] > lo[:2]) and np.all(pos[:2] < hi[:2])
        assert np.linalg.norm(pos[:2] - [0.25, 0.1]) < 0.08  # near the exit, not the centre
        assert 0.0 < pos[2] < 0.05  # resting on the table again
    finally:
        world.close()


# ---- one whole trial through the live service --------------------------------------------------
def test_a_smoke_trial_through_the_live_service_writes_a_consistent_report(server, tmp_path, capsys):
    from multigrasp.cli import main

    out = tmp_path / "clear"
    assert (
        main(
            ["clear-table", "--url", server.url, "--smoke", "--seed", "3", "--out", str(out), "--no-progress"]
        )
        == 0
    )
    printed = capsys.readouterr().out
    assert "| 5type | 1 |" in printed and "0.808" in printed  # our row next to the paper's

    report = json.loads((out / "report.json").read_text())
    s = report["summary"]["5type"]
    (trial,) = report["trials"]
    assert trial["initial_objects"] == 3 and s["trials"] == 1
    assert s["attempts"] >= 1  # grasps were executed, so the counts below are not vacuous
    assert s["attempts"] == s["successes"] + s["failures"] == trial["attempts"]
    assert s["removal_rate"] == pytest.approx(s["removed"] / s["initial_objects"])
    assert s["success_rate"] == pytest.approx(s["successes"] / s["attempts"] if s["attempts"] else 0.0)
    assert sum(s["types_executed"].values()) == s["attempts"]
    assert sum(s["failures_by_cause"].values()) == s["failures"]
    assert trial["stop_reason"] in (CLEARED, REPEATED_FAILURE, NO_REACHABLE, ATTEMPT_CAP)
    assert s["service_requests"] >= 1 and s["mean_service_latency_ms"] > 0  # grasps came over HTTP
    assert s["model_types"] == SPEC.type_names and not s["masked"]

    log = [json.loads(line) for line in (out / "attempts.jsonl").read_text().splitlines()]
    assert len(log) == s["attempts"]
    # every removed object left in exactly one successful grasp's hand
    removed = [i for a in log for i in a["held"]]
    assert len(removed) == len(set(removed)) == s["removed"]
    assert all(a["outcome"] == "success" for a in log if a["held"])
    for a in log:
        assert a["type"] in SPEC.type_names and 0.0 <= a["probability"] <= 1.0
        assert np.isclose(np.linalg.norm(a["quaternion"]), 1.0)
    if trial["stop_reason"] == CLEARED:
        assert s["removed"] == 3
    png = out / "trials" / "5type-trial00.png"
    assert png.stat().st_size > 20_000 and png.read_bytes()[:4] == b"\x89PNG"
    assert "| 5type |" in (out / "report.md").read_text()

    # a second run with the same settings resumes: nothing is re-run, the same report comes back
    stamp = (out / "trials" / "5type-trial00.json").stat().st_mtime_ns
    assert (
        main(
            ["clear-table", "--url", server.url, "--smoke", "--seed", "3", "--out", str(out), "--no-progress"]
        )
        == 0
    )
    again = json.loads((out / "report.json").read_text())["summary"]["5type"]
    assert again["attempts"] == s["attempts"] and again["removed"] == s["removed"]
    assert (out / "trials" / "5type-trial00.json").stat().st_mtime_ns == stamp


def test_config_errors_name_the_problem(server, tmp_path):
    from multigrasp.errors import InputError
    from multigrasp.sim.clearing.runner import ClearConfig

    with pytest.raises(InputError, match="unknown system"):
        ClearConfig(urls={"3type": server.url}, out=str(tmp_path), systems=["3type"]).validate()
    with pytest.raises(InputError, match="no service URL"):
        ClearConfig(urls={"5type": server.url}, out=str(tmp_path), systems=["5type", "1type"]).validate()


def test_a_resumed_run_keeps_only_trials_made_with_the_same_settings_model_and_scenes(tmp_path):
    from multigrasp.sim.clearing.runner import ClearConfig, load_done, trial_seed
    from multigrasp.sim.clearing.scene import GENERATOR, shipped_digest

    cfg = ClearConfig(urls={"5type": "http://127.0.0.1:1"}, out=str(tmp_path), systems=["5type"], trials=3)
    (tmp_path / "trials").mkdir()
    scene = {"generator": GENERATOR}
    table = shipped_digest(trial_seed(0, 0), 3, 10)  # trial 0 ran on the shipped table
    for trial, record in enumerate(
        [
            {"fingerprint": cfg.fingerprint(), "model_id": "A", "scene": scene, "scene_digest": table},
            {"fingerprint": "other", "model_id": "A", "scene": scene},
            {"fingerprint": cfg.fingerprint(), "model_id": "A", "scene": {}},  # an older scene generator
        ]
    ):
        (tmp_path / "trials" / f"5type-trial{trial:02d}.json").write_text(json.dumps(record))
    assert list(load_done(cfg, {"5type": "A"})) == [("5type", 0)]
    assert load_done(cfg, {"5type": "B"}) == {}  # another model: everything runs again
    more_objects = ClearConfig(urls=cfg.urls, out=str(tmp_path), systems=["5type"], trials=2, n_pile=5)
    assert load_done(more_objects, {"5type": "A"}) == {}


# ---- the systems beyond the paper, briefly ----------------------------------------------------
def test_history_and_segments_systems_run_a_short_trial_through_the_live_service(server, tmp_path):
    """``5type+history`` sends the trial's failures so far with every request (the service echoes
    how many it read), ``5type+segments`` turns the segmentation on; both on the 5-type model,
    on the same scene as ``5type``."""
    from multigrasp.sim.clearing import report
    from multigrasp.sim.clearing.runner import ClearConfig, run_seeds

    systems = ["5type+history", "5type+segments"]
    cfg = ClearConfig(
        urls=dict.fromkeys(systems, server.url),
        out=str(tmp_path / "extras"),
        systems=systems,
        trials=1,
        seed=3,
        n_large=1,
        n_pile=2,
        max_attempts=5,
    )
    results = run_seeds(cfg)
    by = {r["system"]: r for r in results}
    assert set(by) == set(systems)
    assert by["5type+history"]["scene_seed"] == by["5type+segments"]["scene_seed"]  # the same trial
    assert by["5type+history"]["scene_digest"] == by["5type+segments"]["scene_digest"]  # ... and table
    for r in results:
        assert r["model_types"] == SPEC.type_names and not r["masked"] and 1 <= r["attempts"] <= 5
    failures = 0
    for a in by["5type+history"]["attempt_log"]:
        assert a["failures_sent"] == failures  # every earlier failure, and only those
        assert a["history_failures"] == (failures or None)  # ... and the service read them
        assert a["segments"] is None
        failures += a["outcome"] != "success" and a["cause"] != "sim_failure"
    for a in by["5type+segments"]["attempt_log"]:
        assert a["failures_sent"] == 0 and a["segments"] >= 1  # the service segmented the cloud
        assert a["history_failures"] is None and a["history_downweighted"] is None
    summary = report.write(cfg.out, results, {"trials": 1, "seed": 3, "n_large": 1, "n_pile": 2})
    for system in systems:
        s = summary[system]
        lo, hi = s["success_ci"]
        assert 0.0 <= lo <= s["success_rate"] <= hi <= 1.0
        lo, hi = s["removal_ci"]
        assert 0.0 <= lo <= s["removal_rate"] <= hi <= 1.0
        assert s["attempts_per_trial_ci"] == [s["attempts"], s["attempts"]]  # one trial: no spread
    md = (tmp_path / "extras" / "report.md").read_text()
    assert "Wilson 95 %" in md and "Every system started each of the 1 trials from the same table" in md
    assert json.loads((tmp_path / "extras" / "report.json").read_text())["scenes"]["identical_across_systems"]


def test_the_report_warns_when_systems_of_a_trial_started_from_different_tables():
    from multigrasp.sim.clearing import report

    def record(system, seed, trial, x):
        return {"system": system, "seed": seed, "trial": trial, "scene": {"positions": [[x, 0.0, 0.1]]}}

    same = [record("5type", 0, 0, 0.1), record("1type", 0, 0, 0.1), record("5type", 1, 0, 0.3)]
    assert report.scene_check(same) == {"tables": 2, "identical_across_systems": True, "differing": []}
    check = report.scene_check([*same, record("1type", 1, 0, 0.2)])
    assert not check["identical_across_systems"]
    assert [(d["seed"], d["trial"], sorted(d["digests"])) for d in check["differing"]] == [
        (1, 0, ["1type", "5type"])
    ]
    assert "seed 1 trial 0" in report._scene_line(check) and "not paired" in report._scene_line(check)


def test_two_seeds_pool_their_trials_and_a_repeated_seed_is_refused(tmp_path):
    from multigrasp.errors import InputError
    from multigrasp.sim.clearing.runner import ClearConfig, run_seeds

    cfg = ClearConfig(urls={"5type": "http://127.0.0.1:1"}, out=str(tmp_path), systems=["5type"])
    with pytest.raises(InputError, match="repeat"):
        run_seeds(cfg, [0, 0])


# ---- intervals -----------------------------------------------------------------------------------------
def test_wilson_interval_matches_the_textbook_values():
    from multigrasp.sim.clearing.report import wilson

    lo, hi = wilson(8, 10)  # (p + z²/2n ± z·sqrt(p(1−p)/n + z²/4n²)) / (1 + z²/n), z = 1.96
    assert (lo, hi) == (pytest.approx(0.4902, abs=1e-4), pytest.approx(0.9433, abs=1e-4))
    assert wilson(0, 13)[0] == 0.0 and wilson(13, 13)[1] == pytest.approx(1.0)
    assert wilson(0, 0) is None
    assert (
        wilson(66, 130)[1] - wilson(66, 130)[0] < wilson(33, 65)[1] - wilson(33, 65)[0]
    )  # more data, narrower


def test_bootstrap_over_trials_is_seeded_and_brackets_the_mean():
    from multigrasp.sim.clearing.report import bootstrap_mean_ci

    x = [9, 14, 11, 20, 12, 8, 15, 13, 10, 17]
    a, b = bootstrap_mean_ci(x), bootstrap_mean_ci(x)
    assert a == b and a[0] < np.mean(x) < a[1]
    assert min(x) <= a[0] and a[1] <= max(x)
    assert bootstrap_mean_ci([7]) == [7.0, 7.0] and bootstrap_mean_ci([]) is None


def test_the_report_says_whether_5type_beats_each_system_beyond_the_intervals():
    from multigrasp.sim.clearing.report import comparison_markdown, removal_comparison, wilson

    def row(removed, placed):
        return {"removal_rate": removed / placed, "removal_ci": wilson(removed, placed)}

    summary = {
        "5type": row(100, 130),
        "2type": row(60, 130),
        "1type": row(112, 130),
        "5type+history": row(129, 130),
    }
    verdicts = {c["system"]: c["verdict"] for c in removal_comparison(summary)}
    assert verdicts == {"2type": "beats", "1type": "overlap", "5type+history": "below"}
    text = comparison_markdown(summary)
    assert "beats 2type beyond the 95 % intervals" in text
    assert "does not beat 1type beyond the 95 % intervals" in text
    assert "is below 5type+history" in text


# ---- the process pool the trials run on (shared with datagen) --------------------------------------------
def test_the_trial_pool_retries_a_dead_worker_and_stops_at_an_error():
    """``TaskPool`` as the runner uses it for ``--workers N``: a task whose worker dies every
    time is given up on after its retries; one that raises stops the run with its error
    (``retry_errors=False``: a trial's error is not retried)."""
    import operator
    import os

    from multigrasp.sim.pool import TaskPool

    logs: list[str] = []
    dies = TaskPool(os._exit, workers=1, on_result=lambda k, r: None, max_retries=1, log=logs.append)
    assert dies.run([17]) == [17]
    assert logs == [
        "task 17: its worker process died (exit code 17); retrying (1/1)",
        "task 17: giving up after 1 retries (its worker process died (exit code 17))",
    ], logs
    got: dict = {}
    halves = TaskPool(operator.truediv, (2,), workers=2, on_result=got.__setitem__, retry_errors=False)
    assert halves.run([4, 6, 8]) == [] and got == {4: 2.0, 6: 3.0, 8: 4.0}
    got.clear()
    by_zero = TaskPool(
        operator.truediv, (0,), workers=1, on_result=got.__setitem__, retry_errors=False, log=logs.append
    )
    with pytest.raises(ZeroDivisionError):
        by_zero.run([1])
    assert got == {}
