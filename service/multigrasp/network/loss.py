"""The paper's loss (eq. 2): the sum over the n grasp types of each type's binary
cross-entropy, each type with its own two-way softmax.

Why summed per-type means instead of one big mean: each type is its own classification
problem; summing keeps every type's gradient at the same scale whatever n is, exactly as
n separate networks would see it. Labels of −1 (the simulator failed on that attempt) are
masked out of their type only.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def summed_cross_entropy(
    logits: torch.Tensor,
    labels: torch.Tensor,
    class_weights: torch.Tensor | None = None,
) -> torch.Tensor:
    """Σ_i mean_b w_i[y_bi] · CE(softmax(logits_bi), y_bi).

    ``logits``: B×n×2; ``labels``: B×n with 1 (held), 0 (dropped), −1 (ignored);
    ``class_weights``: optional n×2 (weight of a negative, of a positive) per type — the
    class-imbalance handling (``pos_weight`` = weight of a positive relative to a negative).
    The mean divides by the number of valid labels (not the weight sum), so a weight of 2 on
    positives really doubles their pull. A type with no valid label in the batch adds 0.
    """
    if logits.dim() != 3 or logits.shape[-1] != 2:
        raise ValueError(f"logits must be B×n×2, got {tuple(logits.shape)}")
    if labels.shape != logits.shape[:2]:
        raise ValueError(f"labels must be B×n = {tuple(logits.shape[:2])}, got {tuple(labels.shape)}")
    labels = labels.long()
    valid = labels >= 0
    target = labels.clamp(min=0)
    ce = F.cross_entropy(logits.float().reshape(-1, 2), target.reshape(-1), reduction="none")
    ce = ce.view_as(target) * valid
    if class_weights is not None:
        w = class_weights.to(ce.device, ce.dtype)  # n×2
        ce = ce * torch.gather(w.unsqueeze(0).expand(len(target), -1, -1), 2, target.unsqueeze(-1)).squeeze(
            -1
        )
    count = valid.sum(0).clamp(min=1)
    return (ce.sum(0) / count).sum()


def class_weights_from_labels(labels: torch.Tensor, max_weight: float = 5.0) -> torch.Tensor:
    """n×2 weights that balance each type's classes: weight of a positive = #neg/#pos
    (``pos_weight``), negatives 1; or of a negative = #pos/#neg when positives dominate, so
    the rarer class is up-weighted and the common one keeps weight 1. Clipped to
    ``max_weight`` so a type with a handful of one class does not explode."""
    labels = labels.long()
    pos = (labels == 1).sum(0).float()
    neg = (labels == 0).sum(0).float()
    w = torch.ones(labels.shape[1], 2)
    ratio = neg / pos.clamp(min=1)
    w[:, 1] = torch.where(ratio > 1, ratio, torch.ones_like(ratio))
    w[:, 0] = torch.where(ratio < 1, 1 / ratio.clamp(min=1e-6), torch.ones_like(ratio))
    return w.clamp_(max=max_weight)
