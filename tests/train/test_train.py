"""Training, evaluation and the quick model, on shards in the real shard format.

Uses the simulation's fixture shard when it exists (``tests/fixtures/shard-fixture.npz``);
otherwise writes a shard of box objects whose labels are a fixed function of their
geometry (see ``test_network.box_scene``), so the tests still check learning, not plumbing.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from helpers.cli import run_cli
from helpers.paths import FIXTURE_GRIPPER, FIXTURE_SHARD, ROOT
from multigrasp.gripper import load_gripper
from multigrasp.network import load_model
from multigrasp.train.dataset import load_dataset, make_split
from multigrasp.train.evaluate import metrics_table, roc_auc
from multigrasp.train.quick import train_quick
from multigrasp.train.trainer import TrainOptions, train

torch.set_num_threads(1)
FIXTURE = FIXTURE_SHARD


def write_box_shard(path: Path, n_samples: int = 48, per_sample: int = 6, seed: int = 0) -> Path:
    """A shard (ARCHITECTURE.md format) of single boxes on nothing, two views per sample."""
    rng = np.random.default_rng(seed)
    spec = load_gripper()
    pts, offs, views, cams, objs = [], [0], [], [], []
    cpos, crot, csample, labels = [], [], [], []
    sizes = {f"box_{i}": rng.uniform(0.008, 0.06, 3) for i in range(8)}
    names = list(sizes)
    for s in range(n_samples):
        name = names[s % len(names)]
        half = sizes[name] * rng.uniform(0.9, 1.1, 3)
        m = 1500
        p = rng.uniform(-1, 1, (m, 3)) * half
        ax = rng.integers(0, 3, m)
        p[np.arange(m), ax] = np.sign(rng.uniform(-1, 1, m)) * half[ax]
        centre = rng.uniform(-0.2, 0.2, 3)
        pts.append(p + centre)
        offs.append(offs[-1] + m)
        views.append((np.arange(m) % 2).astype(np.uint8))
        cams.append(np.tile(np.eye(4, dtype=np.float32), (2, 1, 1)))
        objs.append(name)
        for _ in range(per_sample):
            a, b = rng.choice(3, 2, replace=False)
            z, x = -np.eye(3)[a], np.eye(3)[b]
            crot.append(np.stack([x, np.cross(z, x), z], axis=1))
            cpos.append(centre + np.eye(3)[a] * half[a])
            csample.append(s)
            w, d = 2 * half[b], 2 * half[a]
            labels.append([0.04 < w < 0.10, 0.02 < w < 0.08, w > 0.03 and d > 0.03, w < 0.06, w < 0.04])
    meta = {"gripper_hash": spec.hash, "type_names": spec.type_names, "seed": seed, "source": "test boxes"}
    np.savez_compressed(
        path,
        points=np.concatenate(pts).astype(np.float16),
        point_offsets=np.array(offs, np.int64),
        point_view=np.concatenate(views),
        camera_poses=np.array(cams, np.float32),
        object_id=np.array(objs),
        object_scale=np.ones(n_samples, np.float32),
        object_mass=np.ones(n_samples, np.float32),
        cand_positions=np.array(cpos, np.float32),
        cand_rotations=np.array(crot, np.float32),
        cand_sample=np.array(csample, np.int32),
        labels=np.array(labels, np.int8),
        meta=json.dumps(meta),
    )
    return path


@pytest.fixture(scope="module")
def box_shard(tmp_path_factory) -> Path:
    """Labels that are a fixed function of geometry: generalisation is checkable."""
    return write_box_shard(tmp_path_factory.mktemp("shards") / "boxes-000.npz")


@pytest.fixture(scope="module")
def shard(box_shard) -> Path:
    """The simulation's fixture shard (real PyBullet labels) when it exists."""
    return FIXTURE if FIXTURE.is_file() else box_shard


def test_auc_and_metrics_hand_checked():
    assert roc_auc(np.array([0.1, 0.4, 0.35, 0.8]), np.array([0, 0, 1, 1])) == pytest.approx(0.75)
    probs = np.array([[0.9, 0.2], [0.6, 0.7], [0.2, 0.1], [0.4, 0.9]])
    labels = np.array([[1, 0], [0, 1], [0, -1], [1, 1]])
    m = metrics_table(probs, labels, ["a", "b"])
    a = m["types"]["a"]
    assert a["acc"] == 0.5 and a["precision"] == 0.5 and a["recall"] == 0.5 and a["majority_acc"] == 0.5
    b = m["types"]["b"]  # label −1 left out: 3 labels, all right
    assert b["n"] == 3 and b["acc"] == 1.0 and b["majority_acc"] == pytest.approx(2 / 3)
    assert m["avg_acc"] == pytest.approx(0.75)


def test_dataset_crops_cache_and_splits(shard, tmp_path):
    ds = load_dataset(shard, 256, cache_dir=tmp_path, progress=False)
    assert ds.crops.shape[1:] == (256, 3) and len(ds) == len(ds.labels) > 0
    assert np.abs(ds.crops.astype(np.float32)).max() < 0.16  # inside the crop box
    again = load_dataset(shard, 256, cache_dir=tmp_path, progress=False)  # from the cache file
    assert again.hash == ds.hash and np.array_equal(again.crops, ds.crops)
    assert len(list(tmp_path.glob("crops-*.npz"))) == 1
    obj = make_split(ds, "object", seed=0)
    test_objs = set(ds.object_id[obj.test])
    assert (
        test_objs
        and not test_objs & set(ds.object_id[obj.train])
        and not test_objs & set(ds.object_id[obj.val])
    )
    rnd = make_split(ds, "random", seed=0)
    assert len(rnd.test) == round(0.15 * len(ds))
    assert not set(rnd.test) & set(rnd.train) and not set(rnd.val) & set(rnd.train)
    assert np.array_equal(make_split(ds, "random", seed=0).test, rnd.test)
    two = ds.select_types(["basic_power", "basic_precision"])
    assert two.labels.shape[1] == 2 and two.type_names == ["basic_power", "basic_precision"]


def test_train_learns_writes_card_and_resumes(box_shard, tmp_path):
    out = tmp_path / "m.pt"
    opts = TrainOptions(
        config="compact",
        split="random",
        seed=0,
        data=str(box_shard),
        out=str(out),
        epochs=6,
        batch_size=16,
        patience=100,
        cache_dir=str(tmp_path / "cache"),
        progress=False,
        threads=1,
    )
    card = train(opts)
    m = card["metrics"]["random"]
    # learned from geometry: clearly better than predicting each type's majority class
    assert m["avg_auc"] > 0.75 and m["avg_acc"] > m["majority_acc"]
    assert card["trained_epochs"] == 6 and card["dataset_hash"] and card["split"]["kind"] == "random"
    summary = json.loads(out.with_suffix(".json").read_text())
    for key in ("avg_acc", "avg_precision", "avg_f1", "majority_acc", "types"):
        assert key in summary["splits"]["random"]
    assert {"params", "trained_epochs", "dataset_hash"} <= summary.keys()
    scorer = load_model(out, load_gripper())
    assert scorer.score(np.zeros((2, 256, 3), np.float32)).shape == (2, 5)
    from multigrasp.train.modelcard import render

    readme = render([out])
    assert "Test metrics, random split" in readme and f"{m['avg_acc']:.3f}" in readme
    # a longer run resumes from the checkpoint instead of starting over
    opts.epochs = 7
    card2 = train(opts)
    assert card2["trained_epochs"] == 7 and len(card2["history"]) == 7
    assert card2["history"][:6] == card["history"]


def short_run(shard, tmp_path, out, **options) -> TrainOptions:
    """Options of a one-epoch, one-thread run on ``shard`` (object split, crops cached in
    ``tmp_path/c``), writing ``out``; ``options`` override any of them."""
    base = {
        "split": "object",
        "data": str(shard),
        "out": str(out),
        "epochs": 1,
        "cache_dir": str(tmp_path / "c"),
    }
    return TrainOptions(**(base | {"progress": False, "threads": 1} | options))


def test_two_type_training(shard, tmp_path):
    out = tmp_path / "2type.pt"
    card = train(short_run(shard, tmp_path, out, types=["basic_power", "basic_precision"]))
    assert card["type_names"] == ["basic_power", "basic_precision"] and card["n_types"] == 2
    assert set(card["metrics"]["object"]["types"]) == {"basic_power", "basic_precision"}


def test_warm_start_carries_a_models_weights_over(shard, tmp_path):
    """--warm-start: a run that trains no epoch ships exactly the source network's weights
    (its card says where they came from); other types are refused, naming the option."""
    from multigrasp.errors import InputError
    from multigrasp.network import read_model_file

    src = train_quick(shard, tmp_path / "src.pt", seed=0, steps=20)
    out = tmp_path / "warm.pt"
    card = train(short_run(shard, tmp_path, out, epochs=0, warm_start=str(src)))
    assert card["warm_start"]["file"] == "src.pt" and card["warm_start"]["member"] == 0
    a, b = read_model_file(src)[0].state_dict(), read_model_file(out)[0].state_dict()
    for k, v in a.items():
        if v.is_floating_point() and "running" not in k:  # batch-norm statistics are recomputed
            assert torch.equal(v, b[k]), k
    with pytest.raises(InputError, match="warm-start"):
        train(short_run(shard, tmp_path, tmp_path / "x.pt", epochs=0, warm_start=str(src), types=["pincher"]))


def test_quick_model_is_trained_not_random(shard, tmp_path):
    path = train_quick(shard, tmp_path / "quick.pt", seed=0, steps=150)
    card = load_model(path).card
    m = card["metrics"]["train"]
    assert m["avg_auc"] > 0.8 and m["avg_acc"] > m["majority_acc"]


def test_cli_train_and_evaluate(shard, tmp_path):
    out = tmp_path / "cli.pt"
    env_py = [sys.executable, "-m", "multigrasp.cli"]
    subprocess.run(
        env_py
        + [
            "train",
            "--data",
            str(shard),
            "--out",
            str(out),
            "--epochs",
            "1",
            "--split",
            "object",
            "--threads",
            "1",
            "--mirror",
            "0.25",
            "--balance",
        ],
        check=True,
        capture_output=True,
        text=True,
        timeout=300,
    )
    recipe = load_model(out).card["training"]  # the recipe options reach the trainer and the card
    assert recipe["mirror"] == 0.25 and recipe["class_weights"] is not None
    res = subprocess.run(
        env_py
        + ["evaluate", str(out), "--data", str(shard), "--split", "object", "--out", str(tmp_path / "table")],
        check=True,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert "avg acc" in res.stdout and "majority class" in res.stdout
    data = json.loads((tmp_path / "table.json").read_text())
    assert data[str(out)]["split"]["kind"] == "object"
    refused = subprocess.run(
        env_py + ["evaluate", str(out), "--data", str(shard), "--split", "random"],
        check=False,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert refused.returncode == 2 and "trained on the 'object' split" in refused.stderr


def test_combined_vs_separate_table(shard, tmp_path, capsys):
    from multigrasp.cli import main as cli

    comb = tmp_path / "combined.pt"
    sep = tmp_path / "separate.pt"
    train(short_run(shard, tmp_path, comb))
    card = train(short_run(shard, tmp_path, sep, arch="separate"))
    from multigrasp.network import build_model, count_parameters

    assert card["arch"] == "separate" and card["params"] == 5 * count_parameters(build_model("compact", 1))
    assert load_model(sep).score(np.zeros((3, 256, 3), np.float32)).shape == (3, 5)
    assert cli(["evaluate", str(comb), str(sep), "--data", str(shard), "--out", str(tmp_path / "t1")]) == 0
    table = (tmp_path / "t1.md").read_text()
    assert "COMBINED" in table and "SEPARATE" in table
    assert table.count("\n| ") >= 4  # header, two models, majority row


def test_evaluate_all_shards_scores_a_model_on_test_objects_of_shards_it_was_not_trained_on(tmp_path):
    """``evaluate --all-shards``: a model trained on fewer shards is scored on the test objects
    of every shard in --data, the same candidates a model trained on all of them is scored on
    (the fixed object split's test objects are never trained on). A random-split model is
    refused: its test set, drawn again from other shards, would overlap what it trained on."""
    from multigrasp.cli import main as cli
    from multigrasp.shards import load_shard
    from multigrasp.sim.objects import load_split

    test_objects = set(load_split()["test"])
    shards = [  # shards holding fixed-split test objects, so the model's test set is that split's
        p
        for p in sorted((ROOT / "data" / "shards").glob("shard-*.npz"))[:40]
        if test_objects & {str(o) for o in load_shard(p)["object_id"]}
    ][:6]
    data = tmp_path / "shards"
    data.mkdir()
    for src in shards[:3]:
        (data / src.name).write_bytes(src.read_bytes())
    model = tmp_path / "three.pt"
    train(short_run(data, tmp_path, model))
    for src in shards[3:]:  # the dataset grows after training
        (data / src.name).write_bytes(src.read_bytes())
    table = tmp_path / "table"
    assert cli(["evaluate", str(model), "--data", str(data), "--out", str(table)]) == 0
    own = json.loads(table.with_suffix(".json").read_text())[str(model)]
    assert cli(["evaluate", str(model), "--data", str(data), "--all-shards", "--out", str(table)]) == 0
    every = json.loads(table.with_suffix(".json").read_text())[str(model)]
    assert own["shards"] == {"scored": 3, "trained_on": 3} and every["shards"] == {
        "scored": 6,
        "trained_on": 3,
    }
    full = load_dataset(data, 256, cache_dir=tmp_path / "c", progress=False)
    assert every["split"]["n_test"] == len(make_split(full, "object", 0).test) > own["split"]["n_test"] > 0
    assert "trained on 3 of these 6 shards" in table.with_suffix(".md").read_text()

    rnd = tmp_path / "random.pt"
    train(short_run(data, tmp_path, rnd, split="random"))
    refused = run_cli("evaluate", str(rnd), "--data", str(data), "--all-shards")
    assert (
        refused.returncode == 2
        and "fixed object split" in refused.stderr
        and "--all-shards" in refused.stderr
    )


def _shifted_shard(src: Path, dst: Path, lift: float, sink: dict[int, float], sim_meta: bool = True) -> Path:
    """``src`` with every sample moved up by ``lift`` (so it rests above the z = 0 support
    plane) and samples ``sink`` (index → dz) moved further, as datagen's objects that fell
    through the plane were; ``sim_meta`` marks it as a simulator shard."""
    with np.load(src, allow_pickle=False) as z:
        d = {k: z[k] for k in z.files}
    pts = d["points"].astype(np.float64)
    pos = d["cand_positions"].astype(np.float64)
    pts[:, 2] += lift
    pos[:, 2] += lift
    for s, dz in sink.items():
        pts[d["point_offsets"][s] : d["point_offsets"][s + 1], 2] += dz
        pos[d["cand_sample"] == s, 2] += dz
    d["points"], d["cand_positions"] = pts.astype(np.float16), pos.astype(np.float32)
    meta = json.loads(str(d["meta"]))
    if sim_meta:
        meta["sim"] = {"dt": 1 / 240}
    d["meta"] = json.dumps(meta)
    np.savez_compressed(dst, **d)
    return dst


def test_objects_that_fell_through_the_support_plane_are_dropped(box_shard, tmp_path):
    """Datagen samples whose object fell through the table (cloud ~9 m below it) were grasped
    with nothing to remove: their labels are other physics. They must not reach training;
    everything resting on the plane must, with the same crops."""
    from multigrasp.shards import SUPPORT_PLANE
    from multigrasp.sim.label import TABLE_PLANE

    assert tuple(SUPPORT_PLANE) == tuple(TABLE_PLANE)
    rest = load_dataset(
        _shifted_shard(box_shard, tmp_path / "rest.npz", 0.3, {}),
        64,
        cache_dir=tmp_path / "c",
        progress=False,
    )
    sunk = {1: -9.4, 5: -9.4, 9: -0.7}
    fell = load_dataset(
        _shifted_shard(box_shard, tmp_path / "fell.npz", 0.3, sunk),
        64,
        cache_dir=tmp_path / "c",
        progress=False,
    )
    with np.load(box_shard) as z:
        per_sample = np.bincount(z["cand_sample"], minlength=len(z["object_id"]))
    lost = int(sum(per_sample[s] for s in sunk))
    assert rest.excluded == {"off_support": 0} and len(rest) == int(per_sample.sum())
    assert fell.excluded == {"off_support": lost} and len(fell) == len(rest) - lost
    kept = ~np.isin(rest.sample, list(sunk))
    assert np.array_equal(fell.crops, rest.crops[kept]) and np.array_equal(fell.labels, rest.labels[kept])
    # a hand-made shard without a support plane (no "sim" in its meta) is not filtered
    free = load_dataset(
        _shifted_shard(box_shard, tmp_path / "free.npz", 0.0, sunk, sim_meta=False),
        64,
        cache_dir=tmp_path / "c",
        progress=False,
    )
    assert len(free) == len(rest) and free.excluded == {"off_support": 0}


def test_hand_is_mirror_symmetric_in_y():
    """The premise of the y → −y augmentation, read from the spec: every type's open-hand
    collision boxes and finger-swept boxes map onto themselves under y → −y."""
    spec = load_gripper()
    flip = np.array([1.0, -1.0, 1.0])

    def corner_sets(boxes):
        return sorted(tuple(np.round(np.sort(c, axis=0).ravel(), 6)) for c in boxes.corners())

    for t in range(spec.n_types):
        for boxes in (spec.collision_boxes(t), spec.swept_boxes(t)):
            mirrored = [c * flip for c in boxes.corners()]
            assert corner_sets(boxes) == sorted(
                tuple(np.round(np.sort(c, axis=0).ravel(), 6)) for c in mirrored
            )
            assert not np.allclose(boxes.corners() * np.array([-1.0, 1.0, 1.0]), boxes.corners())  # x is not


def test_mirror_augmentation_is_the_crop_of_the_mirrored_scene():
    """mirror_y(crop of a scene) = crop of the scene reflected in the candidate's x–z plane
    (same candidate), and mirroring twice is the identity; augment(mirror=1) mirrors."""
    from multigrasp import encode
    from multigrasp.gen import Candidates
    from multigrasp.train.trainer import augment, mirror_y

    rng = np.random.default_rng(3)
    pts = rng.normal(0, 0.05, (4000, 3)) + np.array([0.02, -0.03, 0.04])  # no symmetry at all
    R = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    R[:, 1] = np.cross(R[:, 2], R[:, 0])  # right-handed gripper frame
    c = pts[17]
    y = R[:, 1]
    reflected = pts - 2 * ((pts - c) @ y)[:, None] * y
    cand = Candidates(c[None], R[None], np.array([17]))
    a = encode.local_points(pts, cand.positions, cand.rotations, encode.CROP_BOX)
    b = encode.local_points(reflected, cand.positions, cand.rotations, encode.CROP_BOX)
    assert len(a.xyz) > 100 and len(a.xyz) == len(b.xyz)
    got = mirror_y(torch.from_numpy(a.xyz)).numpy()
    key = lambda q: q[np.lexsort(np.round(q, 5).T)]
    np.testing.assert_allclose(key(got), key(b.xyz), atol=1e-5)
    x = torch.from_numpy(a.xyz[None, :256].copy())
    assert torch.equal(mirror_y(mirror_y(x)), x)
    out = augment(x, 0.0, torch.Generator().manual_seed(0), mirror=1.0)
    np.testing.assert_allclose(key(out[0].numpy()), key(got[:256]), atol=1e-6)
    same = augment(x, 0.0, torch.Generator().manual_seed(0), mirror=0.0)
    np.testing.assert_allclose(key(same[0].numpy()), key(a.xyz[:256]), atol=1e-6)


def test_ensemble_averages_its_members_and_refuses_mismatches(shard, tmp_path):
    """``multigrasp ensemble``: one file whose probabilities are the mean of its members',
    tested on the members' split; members trained unlike are refused with exit 2."""
    from multigrasp.cli import main as cli

    paths = [tmp_path / f"s{s}.pt" for s in (0, 1)]
    for s, p in enumerate(paths):
        train(short_run(shard, tmp_path, p, seed=s))
    out = tmp_path / "ens.pt"
    assert cli(["ensemble", *map(str, paths), "--out", str(out), "--data", str(shard)]) == 0
    # both in fp32: on an AMX CPU "auto" may pick bf16 for one file and not another
    ens = load_model(out, load_gripper(FIXTURE_GRIPPER), bf16=False)
    members = [load_model(p, bf16=False) for p in paths]
    assert ens.card["arch"] == "ensemble" and ens.card["members"] == 2
    assert ens.card["params"] == sum(m.card["params"] for m in members)
    assert ens.mirror_average and ens.card["split"] == members[0].card["split"]
    crops = load_dataset(shard, 256, cache_dir=tmp_path / "c", progress=False).crops[:40].astype(np.float32)
    np.testing.assert_allclose(
        ens.score(crops), np.mean([m.score(crops) for m in members], axis=0), atol=1e-5
    )
    assert {"avg_acc", "avg_auc", "types"} <= ens.card["metrics"]["object"].keys()
    assert [e["seed"] for e in ens.card["ensemble_of"]] == [0, 1]
    assert json.loads(out.with_suffix(".json").read_text())["arch"] == "ensemble"
    other = tmp_path / "2type.pt"
    train(short_run(shard, tmp_path, other, types=["basic_power", "basic_precision"]))
    res = run_cli(
        "ensemble",
        str(paths[0]),
        str(other),
        "--out",
        str(tmp_path / "bad.pt"),
        "--data",
        str(shard),
    )
    assert res.returncode == 2 and "type_names" in res.stderr and not (tmp_path / "bad.pt").exists()


def test_the_default_crop_cache_is_where_the_user_says(shard, tmp_path, monkeypatch):
    """Without ``cache_dir`` the crops are cached under ``$MULTIGRASP_CACHE_DIR`` (else the XDG
    user cache), never beside the data or in the checkout."""
    data = tmp_path / "data"
    data.mkdir()
    (data / shard.name).write_bytes(shard.read_bytes())
    monkeypatch.setenv("MULTIGRASP_CACHE_DIR", str(tmp_path / "cache"))
    load_dataset(data, 256, progress=False)
    assert len(list((tmp_path / "cache" / "crop-cache").glob("crops-*.npz"))) == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cache", "data"]
    assert [p.name for p in data.iterdir()] == [shard.name]
    monkeypatch.delenv("MULTIGRASP_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    from multigrasp.train.dataset import default_cache_dir

    assert default_cache_dir() == tmp_path / "xdg" / "multigrasp"
