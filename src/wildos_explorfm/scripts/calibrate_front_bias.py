#!/usr/bin/python3
"""The frontier head's output bias, calibrated so that F_vis > tau_front (the scorer's and the
evaluation's threshold, paper Table I: 0.6) selects what the best threshold on the validation
frames selects. Trained with the paper's weighted BCE, the skip head of 2026-12-17 marked only
the frontier band's core at 0.6 (precision 0.97, recall 0.51); its F1 peaked at a threshold
near 0.05. The head ends in a 1x1 Conv, a bilinear resize and a sigmoid, so adding
b = logit(tau_front) - logit(t) to the Conv's bias moves the threshold t to tau_front exactly.

train_explorfm.py calls best_bias() on the validation frames before it exports.
"""
import math

import torch

THRESHOLDS = [0.01, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]


def logit(p):
    return math.log(p / (1.0 - p))


def f1(pred, truth):
    tp = (pred & truth).sum().item()
    return 2 * tp / max(1, 2 * tp + (pred & ~truth).sum().item() + (~pred & truth).sum().item())


@torch.no_grad()
def best_bias(front, truth, tau_front=0.6, thresholds=THRESHOLDS):
    """(bias, threshold, F1): front [N,1,H,W] in [0,1], truth [N,1,H,W] bool; the bias that
    moves the threshold of the best F1 to tau_front. Of equal scores, the threshold nearest
    tau_front: a head already right there is left as it is."""
    scores = [f1(front > t, truth) for t in thresholds]
    k = max(range(len(scores)), key=lambda i: (scores[i], -abs(logit(thresholds[i]) - logit(tau_front))))
    return logit(tau_front) - logit(thresholds[k]), thresholds[k], scores[k]
