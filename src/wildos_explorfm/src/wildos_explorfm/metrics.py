"""The scores of ExploRFM's masks, in one place: the evaluation (eval_explorfm), tau_sim's
calibration (calibrate_tau_sim) and the heads' bias calibration (calibrate_head_bias) must
score a mask the same way, or a threshold calibrated on one score is judged by another.

pred and truth are boolean tensors of one shape (any shape: [N,H,W], [N,1,H,W]).
"""


def iou(pred, truth):
    """|pred & truth| / |pred | truth|; NaN when both are empty (no pixel to score)."""
    inter = (pred & truth).sum().item()
    union = (pred | truth).sum().item()
    return inter / union if union else float("nan")


def f1(pred, truth):
    """2 TP / (2 TP + FP + FN); 0 when both are empty (the denominator is at least 1)."""
    tp = (pred & truth).sum().item()
    return 2 * tp / max(1, 2 * tp + (pred & ~truth).sum().item() + (~pred & truth).sum().item())
