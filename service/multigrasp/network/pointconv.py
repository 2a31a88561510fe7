"""The PointConv feature-encoding layer (Wu et al., CVPR 2019), vectorised over the batch.

A layer maps ``xyz (B×N×3)`` and optional features ``(B×N×C)`` to ``M`` centre points with
new features: sample centres, group ``K`` neighbours per centre (relative xyz concatenated
to the neighbours' features), per-neighbour MLP, kernel-density scale through a DensityNet
(1→16→1, sigmoid), a WeightNet on relative xyz (3→W), the ``C×W`` weighted sum over the
neighbours, then one linear layer to the output width, batch norm and ReLU.

Two groupings, both exact PointConv arithmetic on a neighbourhood, differing in how the
neighbourhood is found — which is where the time goes on a CPU
(``docs/pointconv-cpu.md``):

* ``"knn"`` (the paper's): farthest point sampling and exact k nearest neighbours. One
  squared-distance matrix per layer is computed and reused three times: for the Gaussian
  kernel density of every input point, for FPS (a row gather per step instead of a fresh
  distance computation) and for the kNN of the centres (sampled centres are input points, so
  their rows are already there — no second search). On the CPU, FPS and the k-nearest
  selection run compiled (``_kernels.fps_knn``, a few crops at a time while their matrices
  are in cache) on torch's own distances, so they choose exactly what the torch ops
  (``_group_knn_torch``, kept for autograd and other devices) choose.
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
import math
import threading
from concurrent.futures import ThreadPoolExecutor

import torch
from torch import nn

from .. import _kernels as _k

KNN_CACHE_ELEMS = 8 * 1024 * 1024  # distance-matrix entries per grouping step (32 MB)
_POOL: ThreadPoolExecutor | None = None
_POOL_LOCK = threading.Lock()  # concurrent requests may score at once


def _over_batch(kernel, batched: list, *args) -> None:
    """Run a compiled kernel over the crops of its batched arrays (first dimension), split
    across torch's thread count: the kernels release the GIL, and torch's own threads are
    idle meanwhile. ``batched`` arrays are sliced; ``args`` are passed after them."""
    global _POOL
    bsz = len(batched[0])
    parts = min(torch.get_num_threads(), bsz)
    if parts <= 1:
        kernel(*batched, *args)
        return
    with _POOL_LOCK:
        if _POOL is None or _POOL._max_workers < parts:
            _POOL = ThreadPoolExecutor(max_workers=parts, thread_name_prefix="pointconv")
        pool = _POOL
    cuts = [bsz * i // parts for i in range(parts + 1)]
    futures = [
        pool.submit(kernel, *(a[lo:hi] for a in batched), *args)
        for lo, hi in itertools.pairwise(cuts)
        if hi > lo
    ]
    for f in futures:
        f.result()


def _fps_knn(sq: torch.Tensor, m: int, k: int, centres: torch.Tensor, nbr: torch.Tensor) -> None:
    """``_kernels.fps_knn``: FPS centres and their k nearest neighbours, written in place."""
    a, c, d = sq.numpy(), centres.numpy(), nbr.numpy()
    _over_batch(lambda a_, c_, d_: _k.fps_knn(a_, m, k, c_, d_), [a, c, d])


def _gather_sub_relu(per_point: torch.Tensor, nbr: torch.Tensor, shift: torch.Tensor) -> torch.Tensor:
    """relu(per_point[nbr] − shift) (B×M×K×C) in one compiled pass (``_kernels``)."""
    bsz, m, k = nbr.shape
    out = torch.empty(bsz, m, k, per_point.shape[-1], dtype=per_point.dtype)
    _over_batch(
        _k.gather_sub_relu,
        [per_point.contiguous().numpy(), nbr.contiguous().numpy(), shift.contiguous().numpy(), out.numpy()],
    )
    return out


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
    # in place on aa + bb: the same numbers as ``torch.baddbmm(aa + bb, …)`` without its copy
    d = (aa + bb).baddbmm_(a, b.transpose(1, 2), alpha=-2.0)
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


_MORTON_LUT = _part1by2(torch.arange(1024, dtype=torch.int64)).to(torch.int32)


def morton_order(xyz: torch.Tensor, lo: torch.Tensor, hi: torch.Tensor) -> torch.Tensor:
    """(B×N) permutation putting each crop's points in Z-order over the box [lo, hi]
    (10 bits per axis; the bit interleave is a 1024-entry table lookup, not 15 bit ops)."""
    q = ((xyz - lo) * (1023.0 / (hi - lo))).clamp_(0, 1023).to(torch.int64)
    lut = _MORTON_LUT.to(xyz.device)
    code = lut[q[..., 0]] | (lut[q[..., 1]] << 1) | (lut[q[..., 2]] << 2)
    return code.argsort(dim=-1)


def serial_windows(length: int, stride: int, k: int, device=None) -> tuple[torch.Tensor, torch.Tensor, int]:
    """Centre positions (M,), window indices (M×K) and left padding for a Z-ordered
    sequence: centre m sits at ``m·stride + stride//2`` and its window is the K consecutive
    positions around it, with positions beyond either end replaced by the end point
    (replicate padding, like a ball query's repeats). So the windows are exactly
    ``pad(sequence).unfold(K, stride)`` — what the inference path uses instead of a gather."""
    m = max(1, length // stride)
    pad_left = k // 2 - stride // 2
    centres = (torch.arange(m, device=device) * stride + stride // 2).clamp_(max=length - 1)
    windows = (
        torch.arange(m, device=device)[:, None] * stride - pad_left + torch.arange(k, device=device)[None]
    )
    return centres, windows.clamp_(0, length - 1), pad_left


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
    the linear layer after the weighted sum (docs/paper.md). ``npoint`` (knn) or ``stride``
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
        self._dtab: tuple[torch.Tensor, torch.Tensor, torch.Tensor] | None = None
        self._ftab: tuple | None = None

    def train(self, mode: bool = True) -> PointConv:
        self._dtab = self._ftab = None  # density tables follow the (re)fused weights
        return super().train(mode)

    def group_knn(self, xyz: torch.Tensor):
        """Centres, their k nearest neighbours and every point's density (B×M, B×M×K, B×N).
        Public, like ``group_serial`` and ``weighted_sum``: these are the layer's stages that
        ``bench/score.py`` times one by one."""
        bsz, n, _ = xyz.shape
        k = min(self.k, n)
        # the torch ops for autograd, other devices and dtypes, and m ≥ n
        compiled = (
            xyz.device.type == "cpu"
            and xyz.dtype == torch.float32
            and self.npoint < n
            and not xyz.requires_grad
        )
        if not compiled:
            return self._group_knn_torch(xyz, k)
        centres = torch.empty(bsz, self.npoint, dtype=torch.long)
        nbr = torch.empty(bsz, self.npoint, k, dtype=torch.long)
        density = torch.empty(bsz, n, dtype=xyz.dtype)
        # a few crops at a time, so each crop's N×N matrix is still in cache when FPS and
        # the k-nearest search walk it
        step = max(1, KNN_CACHE_ELEMS // (n * n))
        for s in range(0, bsz, step):
            e = min(bsz, s + step)
            sq = square_distance(xyz[s:e], xyz[s:e])
            _fps_knn(sq, self.npoint, k, centres[s:e], nbr[s:e])
            density[s:e] = self._density(sq)
        return centres, nbr, density

    def _density(self, sq: torch.Tensor) -> torch.Tensor:
        """Gaussian kernel density of every input point within the radius, computed in place
        on the distance matrix (no longer needed): scale, exp, zero beyond the radius."""
        c = -0.5 / (self.sigma * self.sigma)
        kern = sq.mul_(c).exp_()
        if self.radius is not None:
            kern = torch.nn.functional.threshold_(kern, math.exp(c * self.radius * self.radius), 0.0)
        return kern.sum(-1)  # ≥ 1: each point counts itself

    def _group_knn_torch(self, xyz: torch.Tensor, k: int):
        """The same grouping in plain torch ops (autograd, any device; the kernel's test reference)."""
        sq = square_distance(xyz, xyz)
        centres = farthest_point_sample(sq, self.npoint)  # (B×M)
        rows = batched_gather(sq, centres)  # (B×M×N): the centres' rows, no second search
        nbr = rows.topk(k, dim=-1, largest=False, sorted=False).indices
        del rows
        return centres, nbr, self._density(sq)

    def group_serial(self, xyz: torch.Tensor):
        """The same outputs as ``group_knn`` from fixed windows of the serialised crop."""
        bsz, n, _ = xyz.shape
        centres, windows, _ = serial_windows(n, self.stride, self.k, xyz.device)
        density = serial_density(xyz, max(1, self.k // 4), self.sigma)
        return centres.expand(bsz, -1), windows.expand(bsz, -1, -1), density

    def forward(self, xyz: torch.Tensor, feats: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor]:
        if self._fused_ready():
            return self._forward_fused(xyz, feats)
        if self.grouping == "knn":
            centres, nbr, density = self.group_knn(xyz)
            new_xyz = batched_gather(xyz, centres)
            g_xyz = batched_gather(xyz, nbr)
            g_dens = batched_gather(density.unsqueeze(-1), nbr)
            g_feat = batched_gather(feats, nbr) if feats is not None else None
        else:
            centres, nbr, density = self.group_serial(xyz)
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
        y = self.out(self.weighted_sum(x, w))
        return new_xyz, y

    def weighted_sum(self, x: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
        """Σ_k w_k ⊗ x_k per centre → (B×M×W·C): one bmm of (W×K)@(K×C) per centre. W-major
        (not C-major as in the authors' code — a fixed permutation of the next layer's
        weights) because that orientation runs about 2× faster for these tiny matrices."""
        bsz, m, k, c = x.shape
        agg = torch.bmm(w.reshape(bsz * m, k, -1).transpose(1, 2), x.reshape(bsz * m, k, c))
        return agg.view(bsz, m, -1)

    def _fused_ready(self) -> bool:
        return (
            not self.training
            and len(self.mlp) > 0
            and all(l._fused is not None for l in (*self.mlp, self.weightnet, self.density_in, self.out))
        )

    def _forward_fused(
        self, xyz: torch.Tensor, feats: torch.Tensor | None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Inference path, identical arithmetic to :meth:`forward`'s training graph: the first
        per-neighbour linear layer and the WeightNet's linear commute with grouping
        (``W·[p_j − c, f_j] = W·[p_j, f_j] − W_xyz·c``), so both run as one matmul per
        *point* (each point sits in several windows) and the grouped tensor is one gather
        of their pre-activations; the centre's term is one small matmul per centre."""
        bsz, n, _ = xyz.shape
        wp, wcen, bc, h = self._fused_tables(xyz.dtype, xyz.device, same_feats=feats is xyz)
        pts = xyz if (feats is None or feats is xyz) else torch.cat([xyz, feats], dim=-1)
        per_point = torch.matmul(pts, wp)  # B×N×(h+W)
        if self.grouping == "knn":
            centres, nbr, density = self.group_knn(xyz)
            new_xyz = batched_gather(xyz, centres)
            compiled = per_point.device.type == "cpu" and per_point.dtype == torch.float32  # else torch ops
            # B×M×K×(h+W), gathered later together with the centre subtraction and ReLU
            g = None if compiled else batched_gather(per_point, nbr)
            g_dens = batched_gather(density.unsqueeze(-1), nbr).squeeze(-1)
        else:
            centres, nbr, density = self.group_serial(xyz)
            c0, w0 = centres[0], nbr[0].reshape(-1)
            m, k = nbr.shape[1:]
            new_xyz = xyz.index_select(1, c0)
            g_dens = density.index_select(1, w0).view(bsz, m, k)
            # windows as an overlapping view of the padded per-point tensor: the gather and
            # the centre subtraction become one pass writing the grouped tensor
            pad_left = k // 2 - self.stride // 2
            right = (m - 1) * self.stride - pad_left + k - n
            pad_idx = torch.arange(-pad_left, n + max(right, 0), device=xyz.device).clamp_(0, n - 1)
            win = per_point.index_select(1, pad_idx).unfold(1, k, self.stride)[:, :m]  # B×M×C×K
        shift = torch.matmul(new_xyz, wcen).sub_(bc)  # B×M×(h+W): the centre's term − bias
        if self.grouping == "knn" and g is None:
            act = _gather_sub_relu(per_point, nbr, shift)
        elif self.grouping == "knn":
            act = torch.relu_(g.sub_(shift.unsqueeze(2)))
        else:
            act = torch.empty(bsz, m, k, per_point.shape[-1], dtype=xyz.dtype, device=xyz.device)
            torch.relu_(torch.sub(win.transpose(2, 3), shift.unsqueeze(2), out=act))
        x = act[..., :h]
        for layer in self.mlp[1:]:
            x = layer(x)
        scale = g_dens.amin(dim=2, keepdim=True) / g_dens  # inverse density / its max
        # the density scale multiplies a neighbour's features; applied to its W weights
        # instead (Σ_k w_k ⊗ (d_k x_k) = Σ_k (d_k w_k) ⊗ x_k), the narrower of the two
        w = act[..., h:].mul_(self._density_fused(scale).unsqueeze(-1))
        y = self.out(self.weighted_sum(x, w))
        return new_xyz, y

    def _fused_tables(
        self, dtype, device, same_feats: bool
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, int]:
        """(per-point matrix, centre matrix, bias, h): [first MLP layer | WeightNet] as one
        (3+C)×(h+W) matrix acting on [p_j, f_j] (WeightNet rows beyond xyz are zero), the
        3×(h+W) matrix of the centre's term −W_xyz·c, and the joint bias. When the point
        features are the xyz themselves (layer 1) the xyz and feature rows are summed, so
        the per-point matmul takes 3 inputs."""
        key = (dtype, device, same_feats)
        cache = getattr(self, "_ftab", None)
        if cache is not None and cache[0] == key:
            return cache[1]
        w1, b1 = self.mlp[0]._fused
        ww, bw = self.weightnet._fused
        h = w1.shape[1]
        wc = torch.zeros(w1.shape[0], h + ww.shape[1])
        wc[:, :h] = w1
        wc[:3, h:] = ww
        centre = wc[:3].clone()
        if same_feats:
            wc = wc[:3] + wc[3:6]
        to = {"dtype": dtype, "device": device}
        tab = (wc.to(**to), centre.to(**to), torch.cat([b1, bw]).to(**to), h)
        self._ftab = (key, tab)
        return tab

    @torch.no_grad()
    def _density_tables(self) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """The DensityNet (1→16 ReLU →1, then sigmoid) is a function of one scalar: inside
        the sigmoid it is piecewise linear with a kink where each hidden unit turns on. Its
        exact form — sorted kinks and each interval's slope and intercept — replaces a
        16-wide hidden layer per neighbour by one ``bucketize`` and a multiply-add."""
        u, v = self.density_in._fused  # (1×16), (16,)
        u = u[0]
        a, c = self.density_out.weight[0], self.density_out.bias[0]
        moving = u != 0
        kinks = -v[moving] / u[moving]
        kinks = torch.sort(kinks[(kinks > 0) & (kinks < 1)]).values  # the scale lies in (0, 1]
        # one probe point inside each interval of (0, 1] the kinks cut it into
        edges = torch.cat([torch.zeros(1), kinks, torch.ones(1)])
        probes = (edges[1:] + edges[:-1]) / 2
        on = (u[None] * probes[:, None] + v[None]) > 0  # intervals × 16
        slope = (on * (a * u)[None]).sum(1)
        icpt = (on * (a * v)[None]).sum(1) + c
        return kinks.contiguous(), slope, icpt

    def _density_fused(self, s: torch.Tensor) -> torch.Tensor:
        if getattr(self, "_dtab", None) is None:
            self._dtab = self._density_tables()
        kinks, slope, icpt = self._dtab
        seg = torch.bucketize(s, kinks)
        return torch.sigmoid_(torch.take(slope, seg).mul_(s).add_(torch.take(icpt, seg)))
