"""EVAL: the grasp-type network — PointConv encoder + fully connected head → n×2 logits.

One network scores all n grasp types of a candidate at once (COMBINED); the SEPARATE
baseline is n single-type networks with n× the parameters (paper, Table I).

Configurations (``CONFIGS``):

* ``paper`` — the authors' architecture exactly (``docs/paper.md``): 1024 input
  points, four layers (512/256/64/36 centres, K = 32, FPS + kNN), WeightNet 3→32, head
  18432→256→128→64→32→2n. 10,375,918 trainable parameters for n = 5; the authors count
  10,375,938 — the 20 extra are batch-norm scale/shift on the 10 logits, which came with the
  ReLU on the logits that we do not copy (it clips negative logits).
* ``compact`` — the CPU default: 256 input points, serialised (Z-order) neighbourhoods
  (K = 16, stride 4) instead of FPS + kNN, WeightNet 3→8, three layers and a small head.
  Sized so 400 crops score in about a tenth of a second on two cores
  (``bench/score.py``).
"""

from __future__ import annotations

import itertools
from dataclasses import asdict, dataclass

import torch
from torch import nn

from .pointconv import LinearBN, PointConv, morton_order

# The graspable box of the crop (gripper frame, metres): |x| < 0.09, |y| < 0.076,
# −0.085 < z < 0.155 (docs/paper.md). Stored in every model file; the serial grouping also uses
# it to quantise the Morton code.
CROP_BOX = ((-0.09, 0.09), (-0.076, 0.076), (-0.085, 0.155))


def mirror_y(crops: torch.Tensor) -> torch.Tensor:
    """The crops of the scene mirrored in the gripper's x–z plane: y → −y.

    Why the mirrored crop shows the same grasp: the Robotiq 3F hand is symmetric about its
    x–z plane (``grippers/robotiq_3f.toml``: the thumb's base at y = 0 leaning along −x,
    fingers B and C at y = ±0.036 tilting mirror-symmetrically, with the same links and
    torques), so the mirrored hand is the same hand. Reflecting the whole scene (object,
    table, gravity) in the plane through c spanned by the candidate's x and z leaves the
    candidate (c, R) unchanged (x and z lie in the plane, so y = z × x too) and maps each
    point's gripper-frame coordinates (x, y, z) to (x, −y, z); physics is invariant under a
    reflection, so the grasp of every type has the same outcome. The table and gravity are
    not in the crop, so the network only sees y → −y. Not x (thumb vs two fingers) nor z.
    Training uses it as augmentation; the Scorer averages a crop's and its mirror's
    predictions (``inference.mirror_average`` in the model card)."""
    return crops * crops.new_tensor([1.0, -1.0, 1.0])


@dataclass(frozen=True)
class LayerConfig:
    mlp: tuple[int, ...]
    k: int
    sigma: float
    npoint: int | None = None  # knn grouping: number of FPS centres
    stride: int | None = None  # serial grouping: one centre every `stride` points
    radius: float | None = None  # knn: ball cut-off of the density kernel


@dataclass(frozen=True)
class NetConfig:
    name: str
    n_points: int
    grouping: str
    layers: tuple[LayerConfig, ...]
    head: tuple[int, ...]
    weight_dim: int = 32
    xyz_features: bool = True  # first layer's point features are the xyz themselves
    dropout: float = 0.0
    # crops hold the support plane's points too (SceneCloud.table_points), at training and at
    # serving time alike; False for every model trained on table-free crops (no key = False)
    table_in_crop: bool = False

    def to_dict(self) -> dict:
        return asdict(self)

    @staticmethod
    def from_dict(d: dict) -> NetConfig:
        d = dict(d)
        d["layers"] = tuple(LayerConfig(**{**lc, "mlp": tuple(lc["mlp"])}) for lc in d["layers"])
        d["head"] = tuple(d["head"])
        return NetConfig(**d)


CONFIGS: dict[str, NetConfig] = {
    "paper": NetConfig(
        name="paper",
        n_points=1024,
        grouping="knn",
        layers=(
            LayerConfig(mlp=(32, 32, 64), k=32, sigma=0.05, npoint=512, radius=0.1),
            LayerConfig(mlp=(64, 64, 64), k=32, sigma=0.10, npoint=256, radius=0.2),
            LayerConfig(mlp=(128, 128, 256), k=32, sigma=0.20, npoint=64, radius=0.4),
            LayerConfig(mlp=(256, 256, 512), k=32, sigma=0.40, npoint=36, radius=0.8),
        ),
        head=(256, 128, 64, 32),
        weight_dim=32,
    ),
    "compact": NetConfig(
        name="compact",
        n_points=256,
        grouping="serial",
        layers=(
            LayerConfig(mlp=(16, 32), k=16, sigma=0.01, stride=4),
            LayerConfig(mlp=(32, 64), k=16, sigma=0.02, stride=4),
            LayerConfig(mlp=(64, 128), k=16, sigma=0.04, stride=4),
        ),
        head=(128, 64),
        weight_dim=8,
        dropout=0.2,
    ),
}


def _n_centres(cfg: NetConfig) -> int:
    n = cfg.n_points
    for lc in cfg.layers:
        n = min(lc.npoint, n) if cfg.grouping == "knn" else max(1, n // lc.stride)
    return n


class GraspTypeNet(nn.Module):
    """crops (B×N×3, gripper frame, metres) → logits (B×n×2). Softmax over the last axis
    gives each type's success probability independently (n softmaxes, not one)."""

    def __init__(self, config: NetConfig, n_types: int):
        super().__init__()
        self.config, self.n_types = config, n_types
        c = 3 if config.xyz_features else 0
        layers = []
        for lc in config.layers:
            layers.append(
                PointConv(
                    c_in=c,
                    mlp=list(lc.mlp),
                    k=lc.k,
                    sigma=lc.sigma,
                    grouping=config.grouping,
                    npoint=lc.npoint,
                    stride=lc.stride,
                    radius=lc.radius,
                    weight_dim=config.weight_dim,
                )
            )
            c = lc.mlp[-1]
        self.encoder = nn.ModuleList(layers)
        widths = [_n_centres(config) * c, *config.head]
        self.head = nn.ModuleList(LinearBN(a, b) for a, b in itertools.pairwise(widths))
        self.dropout = nn.Dropout(config.dropout) if config.dropout > 0 else None
        self.logits = nn.Linear(widths[-1], 2 * n_types)
        lo = torch.tensor([b[0] for b in CROP_BOX], dtype=torch.float32)
        hi = torch.tensor([b[1] for b in CROP_BOX], dtype=torch.float32)
        self.register_buffer("box_lo", lo, persistent=False)
        self.register_buffer("box_hi", hi, persistent=False)

    def forward(self, crops: torch.Tensor) -> torch.Tensor:
        xyz = crops
        if self.config.grouping == "serial":
            order = morton_order(xyz, self.box_lo, self.box_hi)
            xyz = torch.gather(xyz, 1, order.unsqueeze(-1).expand(-1, -1, 3))
        feats = xyz if self.config.xyz_features else None
        for layer in self.encoder:
            xyz, feats = layer(xyz, feats)
        x = feats.reshape(feats.shape[0], -1)
        for i, fc in enumerate(self.head):
            x = fc(x)
            if self.dropout is not None and i == len(self.head) - 1:
                x = self.dropout(x)
        return self.logits(x).view(-1, self.n_types, 2)

    def fuse_(self) -> GraspTypeNet:
        """Fold batch norm into the linear layers for inference (call after ``eval()``)."""
        for mod in self.modules():
            if isinstance(mod, LinearBN):
                mod.fuse_()
            if isinstance(mod, PointConv):
                mod._dtab = mod._ftab = None
        return self


class SeparateNets(nn.Module):
    """The SEPARATE baseline: one single-type network per grasp type, outputs stacked to the
    same B×n×2 logits so training, evaluation and scoring treat both alike."""

    def __init__(self, config: NetConfig, n_types: int):
        super().__init__()
        self.config, self.n_types = config, n_types
        self.nets = nn.ModuleList(GraspTypeNet(config, 1) for _ in range(n_types))

    def forward(self, crops: torch.Tensor) -> torch.Tensor:
        return torch.cat([net(crops) for net in self.nets], dim=1)

    def fuse_(self) -> SeparateNets:
        for net in self.nets:
            net.fuse_()
        return self


class EnsembleNets(nn.Module):
    """Several COMBINED networks trained with different seeds, scored as one: the mean of
    their per-type probabilities, returned as the log-probabilities log(1 − p̄), log p̄ so
    that the usual softmax over the last axis gives back p̄ exactly.

    Why: the members differ by initialisation, batch order and validation split only, and
    averaging them cancels part of each one's variance. On the object split (337 shards,
    3 seeds, mirror-averaged) the ensemble gave avg accuracy 0.834 against 0.829 for the
    members' mean (159 shards: 0.817 against 0.812) — at 3× the network time."""

    def __init__(self, config: NetConfig, n_types: int, members: int):
        super().__init__()
        if members < 2:
            raise ValueError(f"an ensemble needs at least 2 members, got {members}")
        self.config, self.n_types = config, n_types
        self.nets = nn.ModuleList(GraspTypeNet(config, n_types) for _ in range(members))

    def forward(self, crops: torch.Tensor) -> torch.Tensor:
        probs = torch.stack([torch.softmax(net(crops).float(), dim=-1) for net in self.nets]).mean(0)
        return probs.clamp_min(1e-12).log()

    def fuse_(self) -> EnsembleNets:
        for net in self.nets:
            net.fuse_()
        return self


def resolve_config(config: str | NetConfig | dict) -> NetConfig:
    if isinstance(config, NetConfig):
        return config
    if isinstance(config, dict):
        return NetConfig.from_dict(config)
    if config not in CONFIGS:
        raise ValueError(f"unknown network config {config!r}; known: {', '.join(CONFIGS)}")
    return CONFIGS[config]


def build_model(
    config: str | NetConfig | dict, n_types: int, arch: str = "combined", members: int = 1
) -> nn.Module:
    """A fresh network for ``n_types`` grasp types: ``arch="combined"`` (one net, n×2 logits,
    the paper's method), ``"separate"`` (n single-type nets, the baseline) or ``"ensemble"``
    (``members`` combined nets averaged; made from trained files by ``train.ensemble``)."""
    cfg = resolve_config(config)
    if n_types < 1:
        raise ValueError(f"n_types must be ≥ 1, got {n_types}")
    if arch == "combined":
        return GraspTypeNet(cfg, n_types)
    if arch == "separate":
        return SeparateNets(cfg, n_types)
    if arch == "ensemble":
        return EnsembleNets(cfg, n_types, members)
    raise ValueError(f"arch must be 'combined', 'separate' or 'ensemble', got {arch!r}")


def count_parameters(model: nn.Module) -> int:
    """Trainable parameters (batch-norm scale/shift included, running statistics not)."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)
