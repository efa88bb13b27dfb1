"""A head's output bias, calibrated so that the consumer's threshold (paper Table I: T_vis >
tau_trav = 0.9, F_vis > tau_front = 0.6) selects what the best threshold on the validation
frames selects. Each head ends in a 1x1 Conv, a bilinear resize and a sigmoid, so adding
b = logit(tau) - logit(t) to the Conv's bias moves the threshold t to tau exactly.

Why: trained with the paper's weighted BCE, the skip head of 2026-12-17 marked only the
frontier band's core at 0.6 (its F1 peaked near 0.05); trained without the BatchNorm bug, the
traversability head of 2026-12-21 is unsure of the ground, and its off-road IoU at 0.9 was
0.86 against 0.95 at 0.4. train_explorfm.py calls best_bias() on the validation frames before
it exports: for traversability always (IoU), for frontiers with --front-bias (F1).
"""
import math

import torch

from .metrics import f1, iou  # noqa: F401 (the scores, as the evaluation computes them)

FRONT_THRESHOLDS = [0.01, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
TRAV_THRESHOLDS = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.97, 0.99]


def logit(p):
    return math.log(p / (1.0 - p))


@torch.no_grad()
def best_bias(prob, truth, tau, score, thresholds):
    """(bias, threshold, score): prob [N,1,H,W] in [0,1], truth [N,1,H,W] bool; the bias that
    moves the threshold of the best score to tau. Of equal scores, the threshold nearest tau:
    a head already right there is left as it is."""
    scores = [score(prob > t, truth) for t in thresholds]
    k = max(range(len(scores)), key=lambda i: (scores[i], -abs(logit(thresholds[i]) - logit(tau))))
    return logit(tau) - logit(thresholds[k]), thresholds[k], scores[k]


def front_bias(front, truth, tau_front=0.6):
    return best_bias(front, truth, tau_front, f1, FRONT_THRESHOLDS)


def trav_bias(trav, truth, tau_trav=0.9):
    return best_bias(trav, truth, tau_trav, iou, TRAV_THRESHOLDS)
