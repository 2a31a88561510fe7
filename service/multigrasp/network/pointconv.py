"""The PointConv feature-encoding layer (Wu et al., CVPR 2019), vectorised over the batch.

A layer maps ``xyz (B×N×3)`` and optional features ``(B×N×C)`` to ``M`` centre points with
new features: sample centres, group ``K`` neighbours per centre (relative xyz concatenated
to the neighbours' features), per-neighbour MLP, kernel-density scale through a DensityNet
(1→16→1, sigmoid), a WeightNet on relative xyz (3→W), the ``C×W`` weighted sum over the
neighbours, then one linear layer to the output width, batch norm and ReLU.

Two groupings, both exact PointConv arithmetic on a neighbourhood, differing in how the
neighbourhood is found — which is where the time goes on a CPU
(``/work/shared/notes/pointconv-cpu.md``):

* ``"knn"`` (the paper's): farthest point sampling and exact k nearest neighbours. One
  squared-distance matrix per layer is computed and reused three times: for the Gaussian
  kernel density of every input point, for FPS (a row gather per step instead of a fresh
  distance computation) and for the kNN of the centres (sampled centres are input points, so
  their rows are already there — no second search).
* ``"serial"`` (the ``compact`` config's): points are put in Z-order (Morton code over the
  crop box) once at the input; centres are every ``stride``-th point of that order and a
  neighbourhood is the window of ``K`` consecutive points around its centre — the
  serialised-neighbourhood idea of Point Transformer V3. Grouping becomes a fixed
  ``index_select`` (no distances, no top-k, no sequential FPS loop) and the next layer's
  centres stay in Z-order, so the order is computed once per crop.

All per-neighbour tensors are channels-last (``B×M×K×C``) so every MLP is one large matmul
over the last dimension; batch norm is folded into the preceding linear layer at inference
(:meth:`LinearBN.fuse_`), leaving matmul + bias + in-place ReLU.
"""

from __future__ import annotations

import itertools

import torch
from torch import nn


class LinearBN(nn.Module):
    """Linear → BatchNorm → optional ReLU on the last dimension (channels-last).

    Why not ``Conv2d(1×1)``: the per-neighbour tensors are ``B×M×K×C``; a 1×1 conv wants
    ``B×C×K×M`` and pays for the layout change, while a linear on the last dimension is one
    GEMM. ``fuse_()`` folds the (eval-mode) batch-norm statistics into the weights once so
    inference is a single ``addmm`` + ReLU.
    """

    def __init__(self, c_in: int, c_out: int, relu: bool = True, bn: bool = True):
        super().__init__()
        self.linear = nn.Linear(c_in, c_out)
        self.bn = nn.BatchNorm1d(c_out) if bn else None
        self.relu = relu
        self._fused: tuple[torch.Tensor, torch.Tensor] | None = None

    def train(self, mode: bool = True) -> LinearBN:
        if mode:
            self._fused = None  # weights will change: drop the folded copy
        return super().train(mode)

    @torch.no_grad()
    def fuse_(self) -> None:
        """Fold eval-mode batch norm into the linear layer (inference only)."""
        w, b = self.linear.weight, self.linear.bias
        if self.bn is not None:
            scale = self.bn.weight / torch.sqrt(self.bn.running_var + self.bn.eps)
            w = w * scale[:, None]
            b = (b - self.bn.running_mean) * scale + self.bn.bias
        self._fused = (w.detach().t().contiguous(), b.detach().clone())

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        shape = x.shape
        x2 = x.reshape(-1, shape[-1])
        if not self.training and self._fused is not None:
            wt, b = self._fused
            y = torch.addmm(b.to(x2.dtype), x2, wt.to(x2.dtype))
        else:
            y = self.linear(x2)
            if self.bn is not None:
                y = self.bn(y)
        if self.relu:
            y = torch.relu_(y) if not y.requires_grad else torch.relu(y)
        return y.view(*shape[:-1], y.shape[-1])


# ---- neighbourhood search ----------------------------------------------------------------
def square_distance(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """(B×M×N) squared distances between ``a`` (B×M×3) and ``b`` (B×N×3), via one ``baddbmm``."""
    aa = (a * a).sum(-1, keepdim=True)
    bb = (b * b).sum(-1).unsqueeze(1)
    d = torch.baddbmm(aa + bb, a, b.transpose(1, 2), alpha=-2.0)
    return d.clamp_(min=0.0)


def farthest_point_sample(sqdist: torch.Tensor, m: int) -> torch.Tensor:
    """(B×m) indices chosen by farthest point sampling, from a precomputed (B×N×N) distance
    matrix: each step gathers one row per crop instead of recomputing distances. Starts at
    point 0 (crops are already a random resample, so this is deterministic but unbiased)."""
    bsz, n, _ = sqdist.shape
    if m >= n:
        return torch.arange(n, device=sqdist.device).expand(bsz, n)
    idx = torch.empty(bsz, m, dtype=torch.long, device=sqdist.device)
    rows = torch.arange(bsz, device=sqdist.device)
    far = torch.zeros(bsz, dtype=torch.long, device=sqdist.device)
    mind = sqdist[rows, far].clone()
    idx[:, 0] = far
    for i in range(1, m):
        far = mind.argmax(-1)
        idx[:, i] = far
        torch.minimum(mind, sqdist[rows, far], out=mind)
    return idx


def batched_gather(x: torch.Tensor, idx: torch.Tensor) -> torch.Tensor:
    """``x`` (B×N×C) gathered at ``idx`` (B×...) → (B×...×C) with one ``index_select``."""
    bsz, n, c = x.shape
    offs = (torch.arange(bsz, device=x.device) * n).view(bsz, *([1] * (idx.dim() - 1)))
    flat = (idx + offs).reshape(-1)
    return x.reshape(bsz * n, c).index_select(0, flat).view(*idx.shape, c)


def _part1by2(v: torch.Tensor) -> torch.Tensor:
    """Spread the low 10 bits of ``v`` so there are two zero bits between each (Morton)."""
    v = v & 0x3FF
    v = (v | (v << 16)) & 0x030000FF
    v = (v | (v << 8)) & 0x0300F00F
    v = (v | (v << 4)) & 0x030C30C3
    v = (v | (v << 2)) & 0x09249249
    return v


def morton_order(xyz: torch.Tensor, lo: torch.Tensor, hi: torch.Tensor) -> torch.Tensor:
    """(B×N) permutation putting each crop's points in Z-order over the box [lo, hi]."""
    q = ((xyz - lo) / (hi - lo) * 1023.0).clamp_(0, 1023).to(torch.int64)
    code = _part1by2(q[..., 0]) | (_part1by2(q[..., 1]) << 1) | (_part1by2(q[..., 2]) << 2)
    return code.argsort(dim=-1)


def serial_windows(length: int, stride: int, k: int, device=None) -> tuple[torch.Tensor, torch.Tensor]:
    """Centre positions (M,) and window indices (M×K) for a Z-ordered sequence: centre m sits
    at ``m·stride + stride//2``; its window is the K consecutive points around it, shifted to
    stay inside the sequence (always K distinct points, the centre among them)."""
    m = max(1, length // stride)
    centres = torch.arange(m, device=device) * stride + stride // 2
    centres = centres.clamp_(max=length - 1)
    k = min(k, length)
    start = (centres - k // 2).clamp_(0, length - k)
    windows = start[:, None] + torch.arange(k, device=device)[None]
    return centres, windows


def serial_density(xyz: torch.Tensor, half_window: int, sigma: float) -> torch.Tensor:
    """(B×N) Gaussian kernel density of each point from its ±``half_window`` neighbours in
    Z-order (including itself): a handful of shifted differences, no all-pairs matrix."""
    inv2s2 = -0.5 / (sigma * sigma)
    dens = torch.ones(xyz.shape[:2], dtype=xyz.dtype, device=xyz.device)
    n = xyz.shape[1]
    for s in range(1, min(half_window, n - 1) + 1):
        d = xyz[:, s:] - xyz[:, :-s]
        g = torch.exp((d * d).sum(-1) * inv2s2)
        dens[:, s:] += g
        dens[:, :-s] += g
    return dens


# ---- the layer -----------------------------------------------------------------------------
class PointConv(nn.Module):
    """One PointConv feature-encoding layer.

    ``c_in``: feature channels of the input points (0 for none); ``mlp``: the table's MLP
    column — all but the last width are per-neighbour layers, the last is the output width of
    the linear layer after the weighted sum (FACTS.md). ``npoint`` (knn) or ``stride``
    (serial) sets the number of centres; ``npoint=1`` with knn groups all points.
    """

    def __init__(
        self,
        c_in: int,
        mlp: list[int],
        k: int,
        sigma: float,
        grouping: str = "knn",
        npoint: int | None = None,
        stride: int | None = None,
        radius: float | None = None,
        weight_dim: int = 32,
        density_hidden: int = 16,
    ):
        super().__init__()
        if grouping not in ("knn", "serial"):
            raise ValueError(f"grouping must be 'knn' or 'serial', got {grouping!r}")
        self.grouping, self.k, self.sigma, self.radius = grouping, k, sigma, radius
        self.npoint, self.stride = npoint, stride
        widths = [c_in + 3, *mlp[:-1]]
        self.mlp = nn.ModuleList(LinearBN(a, b) for a, b in itertools.pairwise(widths))
        self.weightnet = LinearBN(3, weight_dim)
        self.density_in = LinearBN(1, density_hidden)
        self.density_out = nn.Linear(density_hidden, 1)
        self.c_mid, self.weight_dim, self.c_out = widths[-1], weight_dim, mlp[-1]
        self.out = LinearBN(self.c_mid * weight_dim, mlp[-1])

    def _group_knn(self, xyz: torch.Tensor):
        n = xyz.shape[1]
        sq = square_distance(xyz, xyz)
        kern = torch.exp(sq * (-0.5 / (self.sigma * self.sigma)))
        if self.radius is not None:
            kern = kern.masked_fill_(sq > self.radius * self.radius, 0.0)
        density = kern.sum(-1)  # ≥ 1: each point counts itself
        del kern
        centres = farthest_point_sample(sq, self.npoint)  # (B×M)
        k = min(self.k, n)
        rows = batched_gather(sq, centres)  # (B×M×N): the centres' rows, no second search
        nbr = rows.topk(k, dim=-1, largest=False, sorted=False).indices
        return centres, nbr, density

    def _group_serial(self, xyz: torch.Tensor):
        bsz, n, _ = xyz.shape
        centres, windows = serial_windows(n, self.stride, self.k, xyz.device)
        density = serial_density(xyz, self.k // 2, self.sigma)
        return centres.expand(bsz, -1), windows.expand(bsz, -1, -1), density

    def forward(self, xyz: torch.Tensor, feats: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor]:
        if self.grouping == "knn":
            centres, nbr, density = self._group_knn(xyz)
            new_xyz = batched_gather(xyz, centres)
            g_xyz = batched_gather(xyz, nbr)
            g_dens = batched_gather(density.unsqueeze(-1), nbr)
            g_feat = batched_gather(feats, nbr) if feats is not None else None
        else:
            centres, nbr, density = self._group_serial(xyz)
            c0, w0 = centres[0], nbr[0].reshape(-1)
            m, k = nbr.shape[1:]
            new_xyz = xyz.index_select(1, c0)
            g_xyz = xyz.index_select(1, w0).view(xyz.shape[0], m, k, 3)
            g_dens = density.index_select(1, w0).view(xyz.shape[0], m, k, 1)
            g_feat = (
                feats.index_select(1, w0).view(xyz.shape[0], m, k, feats.shape[-1])
                if feats is not None
                else None
            )
        rel = g_xyz - new_xyz.unsqueeze(2)  # (B×M×K×3)
        x = rel if g_feat is None else torch.cat([rel, g_feat], dim=-1)
        for layer in self.mlp:
            x = layer(x)
        # inverse density, normalised by its max in each neighbourhood, through the DensityNet
        inv = 1.0 / g_dens
        scale = inv / inv.amax(dim=2, keepdim=True)
        scale = torch.sigmoid(self.density_out(self.density_in(scale)))
        x = x * scale
        w = self.weightnet(rel)  # (B×M×K×W)
        bsz, m = x.shape[:2]
        agg = torch.matmul(x.transpose(2, 3), w)  # (B×M×C×W): the weighted sum over neighbours
        y = self.out(agg.reshape(bsz, m, self.c_mid * self.weight_dim))
        return new_xyz, y
