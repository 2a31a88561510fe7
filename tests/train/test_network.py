"""The grasp-type network: architecture size, loss, learning, model files and the Scorer.

Real crops throughout: box-shaped objects sampled on their surface, candidates approaching
a face, cropped by the real ``multigrasp.encode.crop``; labels are a fixed function of the
object's geometry as seen in the crop (width along the closing axis, depth along the
approach), so a network that learns them is learning from geometry, not noise.
"""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import oracles
import pytest
import torch
from helpers.paths import FIXTURE_SHARD
from multigrasp import encode
from multigrasp.errors import InputError
from multigrasp.gen import Candidates
from multigrasp.gripper import load_gripper
from multigrasp.network import (
    CONFIGS,
    CROP_BOX,
    ModelFileError,
    build_model,
    count_parameters,
    load_model,
    save_model,
    summed_cross_entropy,
)
from multigrasp.network.pointconv import PointConv, _gather_sub_relu, batched_gather, square_distance
from multigrasp.network.scorer import BF16_BATCH_STEP, BF16_MIN_SPEEDUP, Scorer, cpu_has_amx

torch.set_num_threads(1)


def box_scene(n: int, n_points: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``n`` crops (n×n_points×3) of random boxes and their n×5 geometric labels."""
    rng = np.random.default_rng(seed)
    crops = np.zeros((n, n_points, 3), np.float32)
    labels = np.zeros((n, 5), np.int64)
    i = 0
    while i < n:
        half = rng.uniform(0.008, 0.06, 3)
        # points on the box surface
        m = 3000
        pts = rng.uniform(-1, 1, (m, 3)) * half
        face_axis = rng.integers(0, 3, m)
        pts[np.arange(m), face_axis] = np.sign(rng.uniform(-1, 1, m)) * half[face_axis]
        # approach the +a face (moving −a), close along axis b, third axis = y
        a, b = rng.choice(3, 2, replace=False)
        z = -np.eye(3)[a]
        x = np.eye(3)[b]
        y = np.cross(z, x)
        rot = np.stack([x, y, z], axis=1)
        c = np.eye(3)[a] * half[a]
        got, valid = encode.crop(
            pts, Candidates(c[None], rot[None], np.zeros(1, np.int64)), n_points=n_points, seed=i
        )
        if not valid[0]:
            continue
        width, depth = 2 * half[b], 2 * half[a]
        crops[i] = got[0]
        labels[i] = [
            0.04 < width < 0.10,  # wide power: spread fingers around a mid-size object
            0.02 < width < 0.08,
            width > 0.03 and depth > 0.03,  # basic power needs something to wrap
            width < 0.06,
            width < 0.04,  # pincher: small things only
        ]
        i += 1
    return crops, labels


def test_paper_parameter_count_matches_the_authors():
    model = build_model("paper", 5)
    n = count_parameters(model)
    # authors: 10,375,938 (their 20 extra are batch-norm scale/shift on the 10 logits)
    assert abs(n - 10_375_938) <= 0.01 * 10_375_938
    assert n == 10_375_918
    assert count_parameters(build_model("paper", 5, arch="separate")) == 5 * count_parameters(
        build_model("paper", 1)
    )


def test_paper_forward_shape_and_compact_is_small():
    model = build_model("paper", 5).eval()
    crops, _ = box_scene(2, 1024, seed=1)
    with torch.inference_mode():
        out = model(torch.from_numpy(crops))
    assert out.shape == (2, 5, 2) and torch.isfinite(out).all()
    assert count_parameters(build_model("compact", 5)) < 0.05 * count_parameters(model)


@pytest.mark.parametrize("config", ["compact", "paper"])
def test_fused_inference_path_equals_training_graph(config):
    """Inference folds batch norm, moves the first layers before grouping and evaluates the
    DensityNet piecewise; the logits must be those of the plain eval-mode graph."""
    torch.manual_seed(4)
    model = build_model(config, 5)
    crops, _ = box_scene(6, model.config.n_points, seed=4)
    x = torch.from_numpy(crops)
    with torch.no_grad():
        model.train()
        for _ in range(3):  # non-trivial batch-norm statistics
            model(x)
        model.eval()
        plain = model(x)
        fused = model.fuse_()(x)
    assert torch.allclose(plain, fused, atol=1e-4, rtol=1e-4)


@pytest.mark.parametrize("seed", [0, 1])
def test_fps_knn_matches_its_oracle_and_the_torch_grouping(seed):
    """The compiled FPS + k nearest (``_kernels.fps_knn``) against the numpy oracle and the
    torch ops kept for autograd: the same centres, the same neighbour sets, the same density."""
    torch.manual_seed(seed)
    xyz = torch.rand(3, 300, 3) * 0.1
    layer = PointConv(0, [8, 16], k=24, sigma=0.02, npoint=64, radius=0.04)
    centres, nbr, density = layer.group_knn(xyz)
    ref_c, ref_n = oracles.fps_knn(square_distance(xyz, xyz).numpy(), 64, 24)
    assert np.array_equal(centres.numpy(), ref_c)
    assert np.array_equal(np.sort(nbr.numpy(), -1), np.sort(ref_n, -1))
    t_c, t_n, t_d = layer._group_knn_torch(xyz, 24)
    assert torch.equal(centres, t_c) and torch.equal(nbr.sort(-1).values, t_n.sort(-1).values)
    assert torch.equal(density, t_d)


def test_gather_sub_relu_matches_its_oracle_and_the_torch_ops():
    rng = np.random.default_rng(3)
    per_point = rng.normal(size=(4, 200, 40)).astype(np.float32)
    nbr = rng.integers(0, 200, (4, 50, 16))
    shift = rng.normal(size=(4, 50, 40)).astype(np.float32)
    got = _gather_sub_relu(torch.from_numpy(per_point), torch.from_numpy(nbr), torch.from_numpy(shift))
    assert np.array_equal(got.numpy(), oracles.gather_sub_relu(per_point, nbr, shift))
    pp, sh = torch.from_numpy(per_point), torch.from_numpy(shift)
    assert torch.equal(got, torch.relu_(batched_gather(pp, torch.from_numpy(nbr)).sub_(sh.unsqueeze(2))))
    assert 0 < (got > 0).float().mean() < 1


def test_crop_box_agrees_with_encode():
    assert np.allclose(np.array(CROP_BOX).T, encode.CROP_BOX)


def test_loss_is_sum_of_per_type_binary_cross_entropies_hand_computed():
    logits = torch.tensor([[[0.0, 1.0], [2.0, 0.0]], [[1.0, 1.0], [0.0, 3.0]]])  # B=2, n=2
    labels = torch.tensor([[1, 0], [0, -1]])
    # type 0: sample 0 p(1)=e/(1+e) -> -log = log(1+e^-1); sample 1 p(0)=0.5 -> log 2
    t0 = (np.log(1 + np.exp(-1.0)) + np.log(2.0)) / 2
    # type 1: only sample 0 counts (label -1 ignored): p(0)=e^2/(e^2+1)
    t1 = np.log(1 + np.exp(-2.0))
    got = summed_cross_entropy(logits, labels)
    assert got.item() == pytest.approx(t0 + t1, rel=1e-6)
    # class weights: positives of type 0 count 3x
    w = torch.tensor([[1.0, 3.0], [1.0, 1.0]])
    t0w = (3 * np.log(1 + np.exp(-1.0)) + np.log(2.0)) / 2
    assert summed_cross_entropy(logits, labels, w).item() == pytest.approx(t0w + t1, rel=1e-6)


FIXTURE = FIXTURE_SHARD


def _overfit_set(tmp_path) -> tuple[np.ndarray, np.ndarray]:
    """64 real crops of the simulation's fixture shard (real PyBullet labels) when it
    exists, else 64 box crops with geometric labels."""
    n = CONFIGS["compact"].n_points
    if FIXTURE.is_file():
        from multigrasp.train.dataset import load_dataset

        ds = load_dataset(FIXTURE, n, cache_dir=tmp_path, progress=False)
        if len(ds) >= 64:
            return ds.crops[:64].astype(np.float32), ds.labels[:64].astype(np.int64)
    return box_scene(64, n, seed=2)


def test_compact_overfits_64_examples(tmp_path):
    crops, labels = _overfit_set(tmp_path)
    torch.manual_seed(0)
    model = build_model("compact", 5)
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    x, y = torch.from_numpy(crops), torch.from_numpy(labels)
    for _ in range(300):
        opt.zero_grad()
        loss = summed_cross_entropy(model(x), y)
        loss.backward()
        opt.step()
    model.eval()
    with torch.inference_mode():
        ok = y >= 0
        acc = ((model(x).argmax(-1) == y) & ok).sum().item() / ok.sum().item()
    assert acc >= 0.95, f"training accuracy {acc:.3f} after 300 steps"


def _trained_compact(n_types: int = 5, seed: int = 3):
    crops, labels = box_scene(32, CONFIGS["compact"].n_points, seed=seed)
    torch.manual_seed(seed)
    model = build_model("compact", n_types)
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    x, y = torch.from_numpy(crops), torch.from_numpy(labels[:, :n_types])
    for _ in range(20):
        opt.zero_grad()
        summed_cross_entropy(model(x), y).backward()
        opt.step()
    return model.eval(), crops


def _save(tmp_path, model, spec, name="m.pt", types=None, **kw):
    path = tmp_path / name
    save_model(
        path,
        model,
        type_names=types or spec.type_names,
        gripper_name=spec.name,
        gripper_hash=spec.hash,
        dataset_hash="test",
        **kw,
    )
    return path


def test_save_load_round_trip(tmp_path):
    spec = load_gripper()
    model, crops = _trained_compact()
    exact = load_model(_save(tmp_path, model, spec, "fp32.pt", weight_dtype="float32"), spec, bf16=False)
    with torch.inference_mode():
        ref = torch.softmax(model(torch.from_numpy(crops)), -1)[..., 1].numpy()
    assert np.allclose(exact.score(crops), ref, atol=1e-5)  # batch norm folded: fp rounding only
    # the small fp16 file: same outputs after a reload, and close to the fp32 original
    path16 = _save(tmp_path, model, spec, "fp16.pt")
    a, b = load_model(path16, spec, bf16=False), load_model(path16, spec, bf16=False)
    assert np.array_equal(a.score(crops), b.score(crops))
    assert np.abs(a.score(crops) - ref).max() < 0.01
    assert path16.stat().st_size < 0.7 * (tmp_path / "fp32.pt").stat().st_size
    card = a.card
    for key in (
        "config",
        "type_names",
        "gripper_hash",
        "n_points",
        "crop_box",
        "dataset_hash",
        "metrics",
        "version",
    ):
        assert key in card
    assert card["n_points"] == 256 and card["type_names"] == spec.type_names


def test_load_refuses_other_gripper_and_input_size(tmp_path):
    spec = load_gripper()
    model, _ = _trained_compact()
    path = _save(tmp_path, model, spec)
    other = dataclasses.replace(spec, raw_text=spec.raw_text + "\n# another hand\n", name="other_hand")
    with pytest.raises(ModelFileError, match=r"m\.pt.*robotiq_3f.*other_hand"):
        load_model(path, other)
    with pytest.raises(ModelFileError, match=r"m\.pt.*256 points but 1024"):
        load_model(path, spec, n_points=1024)
    wrong_types = _save(tmp_path, model, spec, "types.pt", types=["a", "b", "c", "d", "e"])
    with pytest.raises(ModelFileError, match="not types of gripper"):
        load_model(wrong_types, spec)
    with pytest.raises(ModelFileError, match="no such model file"):
        load_model(tmp_path / "missing.pt", spec)
    (tmp_path / "junk.pt").write_bytes(b"not a model")
    with pytest.raises(ModelFileError, match="not a multigrasp model file"):
        load_model(tmp_path / "junk.pt", spec)


def test_batched_scoring_equals_one_by_one_and_validates_input(tmp_path):
    spec = load_gripper()
    model, crops = _trained_compact()
    scorer = load_model(_save(tmp_path, model, spec), spec, bf16=False)
    scorer.chunk = 7  # several chunks, the last one partial
    batched = scorer.score(crops)
    single = np.concatenate([scorer.score(crops[i : i + 1]) for i in range(len(crops))])
    assert batched.shape == (len(crops), 5) and batched.dtype == np.float32
    assert np.allclose(batched, single, atol=1e-5)
    assert ((batched >= 0) & (batched <= 1)).all()
    assert scorer.score(np.zeros((0, 256, 3), np.float32)).shape == (0, 5)
    with pytest.raises(InputError) as err:
        scorer.score(crops[:, :100])
    assert err.value.field == "crops" and "256" in str(err.value)
    bad = crops.copy()
    bad[0, 0, 0] = np.nan
    with pytest.raises(InputError, match="NaN"):
        scorer.score(bad)


def test_two_type_model_fills_spec_columns(tmp_path):
    spec = load_gripper()
    model, crops = _trained_compact(n_types=2)
    path = _save(tmp_path, model, spec, types=["basic_power", "basic_precision"])
    scorer = load_model(path, spec, bf16=False)
    full = scorer(crops)
    assert full.shape == (len(crops), 5)
    assert np.allclose(full[:, [2, 3]], scorer.score(crops)) and (full[:, [0, 1, 4]] == 0).all()


def test_bf16_autocast_stays_within_0_02_of_fp32(tmp_path):
    spec = load_gripper()
    model, crops = _trained_compact()
    scorer = load_model(_save(tmp_path, model, spec), spec, bf16=False)
    ref = scorer.score(crops[:8], bf16=False)
    low = scorer.score(crops[:8], bf16=True)
    assert np.abs(ref - low).max() <= 0.02
    auto = Scorer(model, scorer.card, spec=spec, bf16="auto")
    if not cpu_has_amx():
        assert not auto.bf16 and auto.bf16_speedup is None
    else:  # bf16 only where it is both close to fp32 and faster on the probe
        close = auto.bf16_error is not None and auto.bf16_error <= 0.02
        assert auto.bf16 == (
            close and auto.bf16_speedup is not None and auto.bf16_speedup >= BF16_MIN_SPEEDUP
        )


def test_bf16_batches_come_in_few_shapes_and_padding_changes_no_score(tmp_path):
    """With AMX, oneDNN compiles and keeps kernels for every input shape: fed every batch size,
    the service grew by hundreds of MB (tests/service/test_load.py caught it on an AMX machine). bf16
    batches are padded to multiples of BF16_BATCH_STEP; the padding must not leak into any
    real crop's score."""
    spec = load_gripper()
    model, crops = _trained_compact()
    scorer = load_model(_save(tmp_path, model, spec), spec, bf16=False)
    scorer.chunk = 24
    seen: set[int] = set()
    hook = scorer.model.register_forward_pre_hook(lambda module, args: seen.add(args[0].shape[0]))
    try:
        low = {k: scorer.score(crops[:k], bf16=True) for k in (1, 5, 16, 17, 24, 31)}
    finally:
        hook.remove()
    assert len(crops) >= 31 and seen == {BF16_BATCH_STEP, 24}, seen
    for k, got in low.items():
        assert got.shape == (k, 5)
        assert np.abs(got - scorer.score(crops[:k], bf16=False)).max() <= 0.02
    # a crop scores the same beside padding copies as beside other real crops of the same batch size
    assert np.allclose(low[5], low[16][:5], atol=1e-6)


def test_mirror_average_scores_a_crop_and_its_mirror_alike(tmp_path):
    """A card with ``inference.mirror_average``: each probability is the mean of the plain
    model's on the crop and on its y-mirror, so a crop and its mirror get the same scores."""
    spec = load_gripper()
    model, crops = _trained_compact()
    plain = load_model(_save(tmp_path, model, spec, "plain.pt"), spec, bf16=False)
    averaged = load_model(
        _save(tmp_path, model, spec, "avg.pt", extra={"inference": {"mirror_average": True}}),
        spec,
        bf16=False,
    )
    mirrored = crops * np.array([1, -1, 1], np.float32)
    assert averaged.mirror_average and not plain.mirror_average
    assert averaged.describe()["mirror_average"] is True
    expected = 0.5 * (plain.score(crops) + plain.score(mirrored))
    assert np.allclose(averaged.score(crops), expected, atol=1e-6)
    assert np.allclose(averaged.score(mirrored), averaged.score(crops), atol=1e-6)
    assert not np.allclose(
        plain.score(mirrored), plain.score(crops), atol=1e-3
    )  # the plain net is not symmetric
    averaged.chunk = 5  # chunking does not change the answer
    assert np.allclose(averaged.score(crops), expected, atol=1e-6)
    chunk = plain.chunk
    plain.set_mirror_average(True)  # the service's MULTIGRASP_MIRROR_AVERAGE override
    assert plain.chunk == chunk // 2 and np.allclose(plain.score(crops), expected, atol=1e-6)
    plain.set_mirror_average(False)
    assert plain.chunk == chunk and not np.allclose(plain.score(crops), expected, atol=1e-3)


TYPES_OF = {"default": None, "2type": ["basic_power", "basic_precision"], "1type": ["pincher"]}


def _loads_scores_and_carries_its_metrics(folder, name: str, spec) -> None:
    """``folder/NAME.pt`` loads against ``spec``, names its types, carries test metrics better
    than each type's base rate (the same as its ``NAME.json``), and scores real crops."""
    scorer = load_model(folder / f"{name}.pt", spec, bf16=False)
    card = scorer.card
    assert card["type_names"] == (TYPES_OF[name] or spec.type_names)
    m = card["metrics"]["object"]
    assert m["n"] > 100 and m["avg_acc"] > m["majority_acc"]  # better than each type's base rate
    summary = json.loads((folder / f"{name}.json").read_text())
    assert summary["splits"]["object"]["avg_acc"] == pytest.approx(m["avg_acc"])
    _, crops = _trained_compact()
    probs = scorer(crops)
    assert probs.shape == (len(crops), spec.n_types) and np.isfinite(probs).all()


@pytest.mark.parametrize("name", list(TYPES_OF))
def test_shipped_models_load_for_this_gripper_and_score(name):
    """The files in models/ are what `make run` and the container serve: they must load
    against this code's gripper spec, carry their test metrics, and score real crops."""
    from helpers.paths import ROOT

    _loads_scores_and_carries_its_metrics(ROOT / "models", name, load_gripper())


@pytest.mark.parametrize("name", list(TYPES_OF))
def test_hand_v2_models_load_only_for_the_v2_hand(name):
    """models/v2/ is served with MULTIGRASP_GRIPPER=robotiq_3f: each file loads against that
    spec and scores, and the default hand's spec refuses it by its hash."""
    from helpers.paths import ROOT

    _loads_scores_and_carries_its_metrics(ROOT / "models" / "v2", name, load_gripper("robotiq_3f"))
    with pytest.raises(ModelFileError, match="trained for gripper"):
        load_model(ROOT / "models" / "v2" / f"{name}.pt", load_gripper(), bf16=False)
