"""Background removal of a photo: the learnt matting net (``nvs.models.matte``) or the border's colours.

``predict_mask_probability`` runs the net at a fixed working size (longer side ``card["work_size"]``),
adds the colour evidence, and upsamples the probability with a guided filter.
"""

from __future__ import annotations

import os

import numpy as np
import torch
import torch.nn.functional as F

from pc4novis import shipped
from pc4novis.nvs.errors import UserError
from pc4novis.nvs.models.matte import FORMAT, WORK_SIZE, MatteNet
from pc4novis.nvs.photo.colour import (
    add_colour_evidence,
    border_background,
    border_channel,
    clean_mask,
    colour_weight,
    remove_background_colour,
)
from pc4novis.nvs.photo.frame import box_context
from pc4novis.nvs.photo.read import read_rgba
from pc4novis.nvs.photo.refine import DEFAULT_REFINE, fill_object_holes, grabcut_in_box, refine_mask


# ---------------------------------------------------------------------------------------------- inference
def load_matte_net(path: str) -> tuple[MatteNet, dict]:
    from pc4novis.nvs.weights import load_helper_net

    net, card = load_helper_net(path, FORMAT, lambda card: MatteNet(tuple(card["channels"]),
                                                                     bool(card.get("context", False)),
                                                                     bool(card.get("border", False)),
                                                                     tuple(card.get("adapters", ()))),
                                "matte")
    # channels-last convolutions: 1.6x faster on the CPU, the same figures (bench/bench_mask_time.py)
    return net.to(memory_format=torch.channels_last), card


def _resized(rgb: np.ndarray, work_size: int) -> torch.Tensor:
    """rgb (H, W, 3) -> (1, 3, h, w) float32 with the longer side ``work_size`` (area when shrinking)."""
    H, W = rgb.shape[:2]
    s = work_size / max(H, W)
    h, w = max(1, round(H * s)), max(1, round(W * s))
    # channels-first and contiguous: torch's area pooling is ~10x slower on the permuted (channels-last) view
    x = torch.from_numpy(np.ascontiguousarray(rgb, dtype=np.float32)).permute(2, 0, 1).contiguous()[None]
    return F.interpolate(x, size=(h, w), mode="area" if s < 1 else "bilinear",
                         **({} if s < 1 else {"align_corners": False}))


@torch.no_grad()
def predict_probability(net: MatteNet, rgb: np.ndarray, work_size: int = WORK_SIZE,
                        background: tuple | None = None) -> np.ndarray:
    """rgb (H, W, 3) 0..1 -> foreground probability (H, W) float32.

    The image is resized so its longer side is ``work_size``, padded by
    edge replication to a multiple the U-Net needs, and the probability is
    resized back (bilinear) to the photo's size. A ``border`` net gets its
    ``border_channel`` at that size, against ``background`` (centres,
    threshold; default: this image's own border).
    """
    H, W = rgb.shape[:2]
    x = _resized(rgb, work_size)
    h, w = x.shape[-2:]
    if net.border:
        ch = border_channel(x[0].permute(1, 2, 0).numpy(), background)
        x = torch.cat([x, torch.from_numpy(ch)[None, None]], 1)
    m = net.multiple
    ph, pw = (-h) % m, (-w) % m
    x = F.pad(x, (pw // 2, pw - pw // 2, ph // 2, ph - ph // 2), mode="replicate")
    p = net(x.contiguous(memory_format=torch.channels_last)).sigmoid()[:, :, ph // 2:ph // 2 + h, pw // 2:pw // 2 + w]
    p = F.interpolate(p, size=(H, W), mode="bilinear", align_corners=False)
    return p[0, 0].numpy()


def _solve3(A: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """x with A x = b for symmetric (..., 3, 3) A and (..., 3) b, by the adjugate (Cramer): the guided filter's
    per-pixel systems, several times faster than LAPACK's batched solve."""
    a, b_, c = A[..., 0, 0], A[..., 0, 1], A[..., 0, 2]
    e, f, i = A[..., 1, 1], A[..., 1, 2], A[..., 2, 2]
    c00, c01, c02 = e * i - f * f, c * f - b_ * i, b_ * f - c * e
    c11, c12, c22 = a * i - c * c, b_ * c - a * f, a * e - b_ * b_
    det = a * c00 + b_ * c01 + c * c02
    x0 = c00 * b[..., 0] + c01 * b[..., 1] + c02 * b[..., 2]
    x1 = c01 * b[..., 0] + c11 * b[..., 1] + c12 * b[..., 2]
    x2 = c02 * b[..., 0] + c12 * b[..., 1] + c22 * b[..., 2]
    return torch.stack([x0, x1, x2], -1) / det[..., None]


def _reflect(n: int, r: int) -> torch.Tensor:
    """Indices -r .. n+r-1 folded into 0..n-1 as scipy.ndimage's mode "reflect" does (d c b a | a b c d | d c ...),
    for any r."""
    j = torch.arange(-r, n + r).remainder(2 * n)
    return torch.where(j < n, j, 2 * n - 1 - j)


def _box_filter(x: torch.Tensor, r: int) -> torch.Tensor:
    """Mean over the (2r+1)^2 window of each pixel of x (1, C, H, W), windows mirrored at the border
    (``_reflect``): differences of running sums along each axis, in float64 (the sums along a 1000-px row reach
    ~1000, where float32's step is 6e-5, against the filter's eps of 1e-3), two channels at a time (all 13 at once
    was 3x slower: out of cache). avg_pool2d at stride 1 was ~6x slower."""
    k = 2 * r + 1
    out = []
    for y in x.split(2, 1):
        for dim in (-2, -1):
            c = y.index_select(dim, _reflect(y.shape[dim], r)).double().cumsum(dim)
            c = torch.cat([torch.zeros_like(c.narrow(dim, 0, 1)), c], dim)
            n = c.shape[dim] - k
            y = c.narrow(dim, k, n) - c.narrow(dim, 0, n)
        out.append((y / (k * k)).float())
    return torch.cat(out, 1)


def guided_filter(guide: np.ndarray, p: np.ndarray, r: int, eps: float = 1e-3) -> np.ndarray:
    """He et al.'s guided filter with a colour guide: edge-aware smoothing of ``p`` (H, W) that follows
    the edges of ``guide`` (H, W, 3) 0..1; box radius ``r`` px (windows mirrored at the border), regulariser
    ``eps``. (H, W) float32.

    In torch, the 13 box filters of the means and (co)variances on one (1, 13, H, W) tensor (every thread; a 12 MP
    photo's filter ~40 -> ~25 ms on 2 threads); the same as the textbook numpy version to ~1e-6
    (``tests/test_matte.py``)."""
    I = torch.from_numpy(np.ascontiguousarray(guide, dtype=np.float32)).permute(2, 0, 1)
    q = torch.from_numpy(np.ascontiguousarray(p, dtype=np.float32))[None]
    H, W = q.shape[-2:]
    pairs = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)]
    means = _box_filter(torch.cat([I, q, I * q, torch.stack([I[i] * I[j] for i, j in pairs])])[None], r)[0]
    mI, mp, mIp, mII = means[:3], means[3], means[4:7], means[7:]
    cov = (mIp - mI * mp).permute(1, 2, 0)
    var = torch.empty(H, W, 3, 3)
    for n, (i, j) in enumerate(pairs):
        var[..., i, j] = var[..., j, i] = mII[n] - mI[i] * mI[j]
    var += eps * torch.eye(3)
    a = _solve3(var.double(), cov.double()).float()  # float64: eps-sized determinants
    b = mp - (a * mI.permute(1, 2, 0)).sum(-1)
    ab = _box_filter(torch.cat([a.permute(2, 0, 1), b[None]])[None], r)[0]
    return ((ab[:3] * I).sum(0) + ab[3]).numpy()


def predict_mask_probability(net: MatteNet, rgb: np.ndarray, work_size: int = WORK_SIZE, object_px: int = 200,
                             margin: float = 0.15, refine: bool = True, colour: float = 12.0) -> np.ndarray:
    """Foreground probability (H, W) of a photo at any resolution, coarse to fine.

    Pass 1 at ``work_size`` finds the object; pass 2 runs on the object's box
    (plus ``margin``) resized so the object spans about ``object_px`` pixels
    (the scales the net trained on), whatever the photo's resolution or the
    object's size in it; then a guided filter (the photo as guide, radius 2 %
    of the object) snaps the probability to the photo's edges -- thin legs
    and wires the half-resolution net blurs; then the colour test's evidence
    is added to the logit, weighted by how well that test agrees with the net
    on this photo (``colour_weight``, at most ``colour``; 0: off). Why: on clean
    backgrounds the colour test finds what the net misses on unseen objects
    (large plain parts, thin legs) and rejects what it wrongly takes (big
    checker squares); validation share IoU >= 0.9 0.821 -> 0.875. Outside the box: 0. (Averaging pass 2 over
    several object sizes, quarter turns or a mirror was measured and dropped: docs/experiment-log.md, R48.)
    """
    from .resize import resize_linear

    H, W = rgb.shape[:2]
    small1 = _resized(rgb, work_size)[0].permute(1, 2, 0).numpy()  # what pass 1 sees
    # a border net's background colours come from the whole photo's border, also for pass 2's crop
    background = border_background(small1) if net.border else None
    p1 = predict_probability(net, rgb, work_size, background)
    m = p1 > 0.5
    if not m.any():
        return p1
    k, colours = 0.0, None
    if colour > 0:  # the pass-1 probability at pass 1's pixels (their centres in the photo)
        iy = np.minimum(((np.arange(small1.shape[0]) + 0.5) * H / small1.shape[0]).astype(int), H - 1)
        ix = np.minimum(((np.arange(small1.shape[1]) + 0.5) * W / small1.shape[1]).astype(int), W - 1)
        k, colours = colour_weight(small1, p1[iy][:, ix], colour)
    ys, xs = np.nonzero(m)
    y0, y1, x0, x1 = ys.min(), ys.max() + 1, xs.min(), xs.max() + 1
    side = max(y1 - y0, x1 - x0)
    g = int(margin * side) + 4
    y0, y1, x0, x1 = max(0, y0 - g), min(H, y1 + g), max(0, x0 - g), min(W, x1 + g)
    crop = rgb[y0:y1, x0:x1]
    ws2 = max(16, int(round(max(crop.shape[:2]) * object_px / side)))
    p2 = predict_probability(net, crop, ws2, background)
    if refine or k > 0:
        # at most at twice the pass-2 resolution (a 24 MP photo stays cheap), then back to the photo
        s = min(1.0, 2.0 * ws2 / max(crop.shape[:2]))
        h, w = max(1, round(crop.shape[0] * s)), max(1, round(crop.shape[1] * s))
        small = crop if s == 1.0 else resize_linear(crop, (h, w), anti_aliasing=True).astype(np.float32, copy=False)
        q = p2 if s == 1.0 else resize_linear(p2, (h, w), anti_aliasing=True)
        if refine:
            q = guided_filter(small, q, max(2, int(round(0.02 * side * s))))
        if k > 0:
            q = add_colour_evidence(q, small, colours, k)
        p2 = q if s == 1.0 else resize_linear(q, crop.shape[:2])
    p = np.zeros((H, W), np.float32)
    p[y0:y1, x0:x1] = np.clip(p2, 0, 1)
    return p


DEFAULT_MATTE = shipped("weights", "matte.safetensors")


_MATTE_NETS: dict = {}


def matte_weights_path(weights: str | None = None) -> str:
    """The matting net's weights: ``weights``, else $PC4NOVIS_MATTE, else ``DEFAULT_MATTE``."""
    return weights or os.environ.get("PC4NOVIS_MATTE") or DEFAULT_MATTE


def _matte_net(path: str | None):
    """The learnt matting net (``nvs.models.matte``), loaded once; None when the weights are not there."""
    path = matte_weights_path(path)
    if path not in _MATTE_NETS:
        _MATTE_NETS[path] = load_matte_net(path) if os.path.isfile(path) else None
    return _MATTE_NETS[path]


def _required_matte_net(weights: str | None):
    net = _matte_net(weights)
    if net is None:
        raise UserError(f"matte weights not found: {matte_weights_path(weights)} (train them with pc4novis train-matte)")
    return net


# the net's foreground threshold: on photos its misses are mostly object parts it is unsure of (p 0.3-0.5), not
# background it takes; chosen on validation data only (0.2-0.5 tried): the pasted renders of the 149 validation
# objects (share IoU >= 0.9 .866 -> .870 at 0.3) and those objects lit like photos on a dark cloth (.44 -> .52,
# bench/bench_dark_cloth.py)
NET_THRESHOLD = 0.3


# the net is unsure of a pixel whose probability lies in UNSURE_BAND; when such pixels are more than UNSURE_SHARE of
# the mask's, the note that asks for --box says so. Read off the stamps validation set (the 95th percentile of its
# right masks, IoU >= 0.9), decided on the others (R52, docs/experiment-log.md); the masks themselves do not change.
UNSURE_BAND = (0.3, 0.7)
UNSURE_SHARE = 0.15


def unsure_share(prob: np.ndarray, threshold: float = NET_THRESHOLD) -> float:
    """Pixels of ``prob`` (H, W) in ``UNSURE_BAND``, as a share of the mask's (prob > ``threshold``); 0 if none."""
    n = int((prob > threshold).sum())
    return float(((prob > UNSURE_BAND[0]) & (prob < UNSURE_BAND[1])).sum() / n) if n else 0.0


def matte_net_mask(rgb: np.ndarray, weights: str | None = None, info: dict | None = None) -> np.ndarray:
    """The learnt matting net's mask (H, W) bool (``nvs.models.matte``; shipped as ``weights/matte.safetensors``,
    ``weights`` or $PC4NOVIS_MATTE for another). ``info``: gets "unsure" (``unsure_share`` of the probability)."""
    net = _required_matte_net(weights)
    prob = predict_mask_probability(net[0], rgb, net[1].get("work_size", 160))
    if info is not None:
        info["unsure"] = unsure_share(prob)
    # no filling of holes by size: many are real gaps (grilles, railings, the space between legs); filling the
    # small ones cost 0.02 of the validation share >= 0.9 -- remove_background fills them by colour instead
    return clean_mask(prob > NET_THRESHOLD, hole_fraction=0)


def unsure_reason(info: dict) -> str | None:
    """The --box note's reason when the net was unsure of its mask (``info`` from ``remove_background``: "unsure",
    and the method's own limit "unsure_max", default ``UNSURE_SHARE``), or None."""
    u = info.get("unsure", 0.0)
    if u <= info.get("unsure_max", UNSURE_SHARE):
        return None
    return (f"is uncertain: the nets' probability lies between {UNSURE_BAND[0]} and {UNSURE_BAND[1]} on "
            f"{100 * u:.0f} % as many pixels as the mask holds")


def colour_mask(rgb: np.ndarray, weights: str | None = None, info: dict | None = None) -> np.ndarray:
    """``remove_background_colour``: the border's colours are background (scikit-image, no weights; ``info``
    stays as it is: the colour test has no probability to be unsure of)."""
    return remove_background_colour(rgb)


# the salient net's foreground threshold (its raw probability, as trained)
SALIENT_THRESHOLD = 0.5


def salient_mask(rgb: np.ndarray, weights: str | None = None, info: dict | None = None) -> np.ndarray:
    """U²-Net-p's mask alone (``nvs.photo.salient``; trained on real photos; ``weights``: the matting net's,
    unused). ``info``: gets "unsure" of its probability."""
    from .salient import salient_probability

    prob = salient_probability(rgb)
    if info is not None:
        info["unsure"] = unsure_share(prob, SALIENT_THRESHOLD)
    return clean_mask(prob > SALIENT_THRESHOLD, hole_fraction=0)


# the matting net backs less than this share of the salient net's mask: it missed the object, and the default is the
# salient net alone. Chosen on the validation sets (real val photos, stamps, the rooms set's validation subjects;
# 0.1-0.5 tried): mean IoU .9233 / .9021 / .9369 -> .9233 / .9071 / .9429 (docs/experiment-log.md)
NET_SUPPORT_MIN = 0.1

# above this border busyness (``colour.border_busyness``: grass, gravel, brick, asphalt) the default is the salient net
# alone: the renders-only net, trained on procedural grounds, disagrees there with a right salient mask and the
# honest stop fired on most right masks. Chosen on the validation sets (real val photos, rooms-val, stamps; limits
# 1.5-8 tried, 2-3 alike): rooms-val right masks stopped 7 -> 2 of 13, means .9233 / .9429 / .9049 -> .9233 / .9503
# / .9049 (bench/experiments/busy_background.py rule; docs/experiment-log.md)
BUSY_BORDER = 2.5


def ensemble_probability(rgb: np.ndarray, weights: str | None = None, info: dict | None = None) -> np.ndarray:
    """The mean of the salient net's probability and the matting net's (``predict_mask_probability``), (H, W);
    the salient net's alone where the photo's border is busy (``BUSY_BORDER``) or the matting net backs less than
    ``NET_SUPPORT_MIN`` of its mask.

    Why both: they fail apart. The salient net, trained on real photos, finds the object in clutter and on
    white-on-white where the renders-only net takes the table or nothing; the matting net keeps exact edges,
    holes and every part of a several-part object where the salient net fills the holes and keeps the most
    salient part. On the validation sets (the 12 real photos, the stamps) the mean beat either alone by .02-.07
    of mean IoU (docs/experiment-log.md). But on busy real backgrounds the renders-only net can miss the object
    altogether, and a mean with its ~0 loses the object. ``info``: gets "agree" (IoU of the two masks), or
    "busy" (the border's busyness) or "net_missed" when the salient net's probability is returned alone."""
    from .colour import border_busyness
    from .salient import salient_probability

    net, card = _required_matte_net(weights)
    ps = salient_probability(rgb)
    busy = border_busyness(rgb)
    if busy > BUSY_BORDER:  # a photographed ground: the salient net alone, its own doubt decides
        if info is not None:
            info["busy"] = busy
        return ps
    return joined_probability(ps, predict_mask_probability(net, rgb, card.get("work_size", 160)), info)


def joined_probability(ps: np.ndarray, pn: np.ndarray, info: dict | None = None) -> np.ndarray:
    """The salient net's probability ``ps`` and the matting net's ``pn`` (H, W) joined: their mean, or ``ps`` alone
    where ``pn``'s mask backs less than ``NET_SUPPORT_MIN`` of its mask (``info``: "net_missed", else "agree")."""
    a, b = ps > SALIENT_THRESHOLD, pn > NET_THRESHOLD
    if a.any() and (a & b).sum() < NET_SUPPORT_MIN * a.sum():
        # the renders-only net missed the object the salient net found (a shoe on brick, a toy on a rock): a mean
        # with its ~0 would halve the object away; the salient net's own doubt decides, no agreement is claimed
        if info is not None:
            info["net_missed"] = True
        return ps
    if info is not None:
        union = int((a | b).sum())
        info["agree"] = float((a & b).sum() / union) if union else 1.0
    return (ps + pn) / 2


# the default's doubt (docs/experiment-log.md, "The salient net"): its mean probability unsure on more than this share
# of the mask's pixels; and the two nets agreeing this well (IoU) overrules the colour test's doubt. Chosen on the
# validation sets (real val photos, stamps): the doubt then flags .96 of masks under IoU .8 and .07 of those >= .9
AUTO_UNSURE_SHARE = 0.2
AGREE = 0.8
DISAGREE = 0.5  # below this the note says the nets disagree (the same masks are flagged: a clearer reason)


def auto_mask(rgb: np.ndarray, weights: str | None = None, info: dict | None = None) -> np.ndarray:
    """The default: ``ensemble_probability`` > 0.5, cleaned. ``info``: "unsure" (of the mean), its limit
    "unsure_max" and "agree"."""
    prob = ensemble_probability(rgb, weights, info)
    if info is not None:
        info["unsure"], info["unsure_max"] = unsure_share(prob, 0.5), AUTO_UNSURE_SHARE
    return clean_mask(prob > 0.5, hole_fraction=0)


# name -> method (rgb (H, W, 3), weights, info) -> mask (H, W) bool (info: None or a dict the method may write
# into, as matte_net_mask's "unsure"). The CLI's --matte choices, the API and the web app read this dict.
# "net" is the renders-only matting net alone, kept for comparison; "auto" falls back when weights are missing
# (resolve_matte).
MATTE_METHODS = {"auto": auto_mask, "salient": salient_mask, "net": matte_net_mask, "colour": colour_mask}


SOURCE = {"auto": "salient+net", "salient": "salient", "net": "net", "colour": "colour"}  # recon.json's mask_source


def resolve_matte(method: str, weights: str | None = None) -> str:
    """The method ``remove_background`` will use: ``method``, its weights checked; "auto" without the matting
    net's weights is "salient" (without those too, "colour")."""
    from .salient import salient_weights_path

    if method not in MATTE_METHODS:
        raise UserError(f"background removal must be one of {', '.join(MATTE_METHODS)}; got {method!r}")
    has_salient = os.path.isfile(salient_weights_path())
    if method == "net":
        _required_matte_net(weights)
    if method == "salient" and not has_salient:
        raise UserError(f"salient-object net weights not found: {salient_weights_path()} (reinstall pc4novis)")
    if method != "auto":
        return method
    has_net = _matte_net(weights) is not None
    return "auto" if has_net and has_salient else "salient" if has_salient else "net" if has_net else "colour"


# photos larger than this are masked at this size and the mask resized back: the methods work at a few hundred
# pixels anyway (the net's passes, the guided filter, GrabCut), and the model's input is 64-128 px
MASK_MAX_SIDE = 1024


def remove_background(rgb: np.ndarray, method: str = "auto", weights: str | None = None,
                      refine: str = DEFAULT_REFINE, fill_holes: bool = True, info: dict | None = None) -> np.ndarray:
    """Foreground mask (H, W) bool of an object photographed on a background, by a ``MATTE_METHODS`` method.

    "net": ``matte_net_mask``; "colour": ``colour_mask``; "auto": the net when its weights exist, else colour.
    Both are cleaned up by ``clean_mask`` (the colour mask's small holes filled too); then ``refine``
    (``nvs.photo.refine.REFINE_METHODS``: none, or grabcut on the photo's colours); then the holes whose colours
    are the object's are filled (``fill_object_holes``; ``fill_holes=False``: not). A photo larger than
    ``MASK_MAX_SIDE`` is masked at that size (area-averaged) and the mask resized back (bilinear, > 0.5).
    ``info`` (a dict): the net's method writes "unsure" into it (``matte_net_mask``; ``unsure_reason``).
    """
    from threadpoolctl import threadpool_limits

    used = resolve_matte(method, weights)
    # numpy's OpenBLAS threads spin-wait after each call and take the cores from torch's passes that follow
    # (12 MP photo, 2 threads: 0.36 -> 0.23 s); the colour test's products are (N, 3) x (3, k): one thread is plenty
    with threadpool_limits(1, user_api="blas"):
        return _remove_background(rgb, used, weights, refine, fill_holes, info)


def _remove_background(rgb: np.ndarray, used: str, weights: str | None, refine: str, fill_holes: bool,
                       info: dict | None = None) -> np.ndarray:
    H, W = rgb.shape[:2]
    if max(H, W) > MASK_MAX_SIDE:
        import cv2

        s = MASK_MAX_SIDE / max(H, W)
        from .read import contiguous_source

        src, k = contiguous_source(rgb)
        small = cv2.resize(src, (max(1, round(W * s)), max(1, round(H * s))), interpolation=cv2.INTER_AREA)[..., :k]
        m = _remove_background(small, used, weights, refine, fill_holes, info)
        return cv2.resize(m.astype(np.uint8) * 255, (W, H), interpolation=cv2.INTER_LINEAR) > 127
    if float(np.ptp(rgb)) < 2.0 / 255:  # one flat colour: there is no object to find
        return np.zeros(rgb.shape[:2], bool)
    m = refine_mask(rgb, MATTE_METHODS[used](rgb, weights, info), refine)
    return fill_object_holes(rgb, m) if fill_holes else m


def foreground(rgba: np.ndarray, mask_path: str | np.ndarray | None = None, matte: str = "auto",
               box: tuple[int, int, int, int] | None = None, refine: str = DEFAULT_REFINE,
               info: dict | None = None) -> tuple[np.ndarray, str]:
    """(mask (H, W) bool, source): the file's alpha ("alpha"), the given mask ("file": a file, or its RGBA
    (H, W, 4) as read), or automatic
    background removal by ``matte`` and ``refine`` (``remove_background``; source "auto-" + ``SOURCE[method]``).

    ``box`` (x0, y0, x1, y1), photo pixels: the object is inside it. Automatic removal then runs on the box
    (with a margin of a tenth of its size, so the method sees background around the object: ``box_mask``) and
    GrabCut starts from that mask inside the box (``grabcut_in_box``); nothing outside the box is foreground. A
    given mask or alpha is cut to the box too. ``info``: as ``remove_background``'s, without a box."""
    H, W = rgba.shape[:2]
    if box is not None:
        x0, y0, x1, y1 = box
        if x0 >= W or y0 >= H:
            raise UserError(f"the box {x0},{y0},{x1},{y1} lies outside the {W}x{H} image")
    if mask_path is not None and not (isinstance(mask_path, str) and not mask_path):
        m = read_rgba(mask_path) if isinstance(mask_path, str) else mask_path
        if m.shape[:2] != (H, W):
            what = mask_path if isinstance(mask_path, str) else "the mask"
            raise UserError(f"mask {what} is {m.shape[1]}x{m.shape[0]}, the image is {W}x{H}")
        return _in_box((m[..., :3].mean(-1) * m[..., 3]) > 0.5, box), "file"
    a = rgba[..., 3]
    if (a < 0.5).any():  # a cut-out (or, all transparent, nothing at all)
        return _in_box(a >= 0.5, box), "alpha"
    used = resolve_matte(matte)
    if box is None:
        return remove_background(rgba[..., :3], used, refine=refine, info=info), f"auto-{SOURCE[used]}"
    rgb = rgba[..., :3]
    return grabcut_in_box(rgb, box_mask(rgb, box, used, refine), box), f"auto-{SOURCE[used]}+box"


def box_mask(rgb: np.ndarray, box: tuple[int, int, int, int], used: str, refine: str = DEFAULT_REFINE) -> np.ndarray:
    """The automatic mask (method ``used``) of the box seen with a margin of a tenth of its size
    (``frame.box_context``), cut to the box: (H, W) bool, what the box prompt's GrabCut starts from. rgb (H, W, 3)
    0..1; box (x0, y0, x1, y1)."""
    H, W = rgb.shape[:2]
    cx0, cy0, cx1, cy1 = box_context(box, (H, W))
    out = np.zeros((H, W), bool)
    # GrabCut's seeds without the holes filled by colour: with them the validation photos' box prompt lost (docs/experiment-log.md)
    out[cy0:cy1, cx0:cx1] = remove_background(rgb[cy0:cy1, cx0:cx1], used, refine=refine, fill_holes=False)
    return _in_box(out, box)


def _in_box(mask: np.ndarray, box: tuple[int, int, int, int] | None) -> np.ndarray:
    if box is None:
        return mask
    x0, y0, x1, y1 = box
    out = np.zeros_like(mask)
    out[y0:y1, x0:x1] = mask[y0:y1, x0:x1]
    return out


def doubtful_mask(mask: np.ndarray, rgb: np.ndarray | None = None, info: dict | None = None) -> str | None:
    """Why an automatic mask looks wrong (a reason to give --box), or None: it reaches two or more image borders,
    covers almost nothing (< 0.5 %) or almost everything (> 90 %), falls apart (its largest piece < 80 %: several
    objects, or one in pieces), or (with the photo ``rgb``) its edge parts no two colours (``close_to_background``:
    white on white, black on black -- where a method guesses), unless two nets agree on it (``info["agree"]`` >=
    ``AGREE``, from ``auto_mask``)."""
    from scipy import ndimage

    from .frame import borders_touched

    share = float(mask.mean())
    if share < 0.005:
        return f"covers only {100 * share:.1f} % of the image"
    if share > 0.9:
        return f"covers {100 * share:.0f} % of the image"
    if borders_touched(mask) >= 2:
        return f"reaches {borders_touched(mask)} image borders and may include background"
    ys, xs = np.nonzero(mask.any(1))[0], np.nonzero(mask.any(0))[0]
    lab, n = ndimage.label(mask[ys[0]:ys[-1] + 1, xs[0]:xs[-1] + 1])  # on its box: a 12 MP photo stays cheap
    if n > 1:
        largest = np.bincount(lab.ravel())[1:].max()
        if largest < 0.8 * mask.sum():
            return (f"is in {n} pieces (the largest holds {100 * largest / mask.sum():.0f} %): several objects, or "
                    "one the mask broke apart")
    agree = (info or {}).get("agree")
    if agree is not None and agree < DISAGREE:
        return (f"is a guess: the salient-object net and the matting net disagree on the object (IoU {agree:.2f}); "
                "the photo may hold several objects or a busy background")
    if rgb is not None and (info or {}).get("agree", 0.0) < AGREE and close_to_background(rgb, mask):
        return "holds nearly the background's colours (a light object on light, a dark one on dark)"
    return None


CLOSE_COLOUR = 12.0  # Lab units: about what tells a white plate from a white sheet in soft light


def close_to_background(rgb: np.ndarray, mask: np.ndarray) -> bool:
    """Whether the colours just inside the mask's edge and just outside it (rings 3 % of the object's size wide)
    have medians closer than ``CLOSE_COLOUR`` in Lab: the edge does not part two colours, so it is a guess.
    rgb (H, W, 3) 0..1, mask (H, W) bool."""
    from scipy import ndimage
    from skimage import color

    ys, xs = np.nonzero(mask.any(1))[0], np.nonzero(mask.any(0))[0]
    if len(ys) == 0:
        return False
    side = max(ys[-1] - ys[0], xs[-1] - xs[0])
    step = -(-side // 400)  # every step-th pixel: the rings' medians need no more, and a 12 MP photo stays cheap
    r = max(2, int(0.03 * side / step))
    g = (r + 1) * step
    y0, y1, x0, x1 = max(0, ys[0] - g), ys[-1] + g + 1, max(0, xs[0] - g), xs[-1] + g + 1
    m, im = mask[y0:y1:step, x0:x1:step], rgb[y0:y1:step, x0:x1:step]
    ring_in = m & ~ndimage.binary_erosion(m, iterations=r)
    ring_out = ndimage.binary_dilation(m, iterations=r) & ~m
    if ring_in.sum() < 8 or ring_out.sum() < 8:
        return False
    lab = color.rgb2lab(np.stack([np.median(im[ring_in], 0), np.median(im[ring_out], 0)])[None].astype(np.float32))[0]
    return float(np.linalg.norm(lab[0] - lab[1])) < CLOSE_COLOUR
