"""Losses and image metrics: SSIM, photometric + auto-mask, smoothness, LSGAN, perceptual.

Images are (B, C, H, W) in [0, 1]; masks (B, 1, H, W) in {0, 1}.
"""

from __future__ import annotations


import torch
import torch.nn.functional as F

C1 = 0.01**2  # (K1 * data_range)^2 with data_range 1, as skimage
C2 = 0.03**2


def _gaussian_window(size: int, sigma: float, dtype, device) -> torch.Tensor:
    x = torch.arange(size, dtype=dtype, device=device) - (size - 1) / 2
    g = torch.exp(-(x**2) / (2 * sigma**2))
    g = g / g.sum()
    return torch.outer(g, g)


def ssim_map(x: torch.Tensor, y: torch.Tensor, window: int = 11, gaussian: bool = True, sigma: float = 1.5,
             padding: str = "valid") -> torch.Tensor:
    """Per-pixel SSIM (Wang et al. 2004), differentiable.

    Args:
        x, y: (B, C, H, W), data range 1.
        window: window size; gaussian: Gaussian (sigma) or uniform window.
        padding: "valid" (no padding: H-window+1 outputs, like skimage's
            cropped mean) or "reflect" (same size; monodepth2's photometric
            loss uses window=3, gaussian=False, padding="reflect").
    Returns:
        (B, C, H', W').
    """
    if x.shape != y.shape or x.ndim != 4:
        raise ValueError(f"ssim needs two (B, C, H, W) tensors of one shape, got {tuple(x.shape)}, {tuple(y.shape)}")
    C = x.shape[1]
    if gaussian:
        w = _gaussian_window(window, sigma, x.dtype, x.device)
    else:
        w = torch.full((window, window), 1.0 / window**2, dtype=x.dtype, device=x.device)
    w = w.expand(C, 1, window, window)
    if padding == "reflect":
        p = window // 2
        x = F.pad(x, (p, p, p, p), mode="reflect")
        y = F.pad(y, (p, p, p, p), mode="reflect")
    elif padding != "valid":
        raise ValueError(f"padding must be 'valid' or 'reflect', got {padding!r}")

    def filt(t):
        return F.conv2d(t, w, groups=C)

    mx, my = filt(x), filt(y)
    sxx = filt(x * x) - mx * mx
    syy = filt(y * y) - my * my
    sxy = filt(x * y) - mx * my
    num = (2 * mx * my + C1) * (2 * sxy + C2)
    den = (mx * mx + my * my + C1) * (sxx + syy + C2)
    return num / den


def ssim(x: torch.Tensor, y: torch.Tensor, window: int = 11, gaussian: bool = True, sigma: float = 1.5) -> torch.Tensor:
    """Mean SSIM per image: (B,). Matches ``skimage.metrics.structural_similarity(...,
    gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=1)``
    averaged over channels (the evaluation metric)."""
    return ssim_map(x, y, window, gaussian, sigma, "valid").mean(dim=(1, 2, 3))


def l1(x: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
    """Mean absolute error per image: (B,)."""
    return (x - y).abs().mean(dim=(1, 2, 3))


def photometric_error(x: torch.Tensor, y: torch.Tensor, alpha: float = 0.85) -> torch.Tensor:
    """L_p (paper eq. 9): alpha/2 (1 - SSIM) + (1 - alpha) |x - y|, per pixel: (B, 1, H, W).

    3x3 box-window SSIM with reflection padding, as monodepth2.
    """
    s = ssim_map(x, y, window=3, gaussian=False, padding="reflect").mean(1, keepdim=True)
    return alpha / 2 * (1 - s) + (1 - alpha) * (x - y).abs().mean(1, keepdim=True)


def smoothness(depth: torch.Tensor, image: torch.Tensor, mask: torch.Tensor | None = None) -> torch.Tensor:
    """Edge-aware smoothness (eq. 10) of d = mean(D) / D, the mean-normalised inverse depth: ()."""
    inv = 1.0 / depth.clamp_min(1e-6)
    if mask is not None:
        mean = (inv * mask).sum(dim=(2, 3), keepdim=True) / mask.sum(dim=(2, 3), keepdim=True).clamp_min(1)
    else:
        mean = inv.mean(dim=(2, 3), keepdim=True)
    d = inv / mean.clamp_min(1e-6)
    dx = (d[..., :, 1:] - d[..., :, :-1]).abs()
    dy = (d[..., 1:, :] - d[..., :-1, :]).abs()
    ix = (image[..., :, 1:] - image[..., :, :-1]).abs().mean(1, keepdim=True)
    iy = (image[..., 1:, :] - image[..., :-1, :]).abs().mean(1, keepdim=True)
    lx, ly = dx * torch.exp(-ix), dy * torch.exp(-iy)
    if mask is None:
        return lx.mean() + ly.mean()
    mx = mask[..., :, 1:] * mask[..., :, :-1]
    my = mask[..., 1:, :] * mask[..., :-1, :]
    return (lx * mx).sum() / mx.sum().clamp_min(1) + (ly * my).sum() / my.sum().clamp_min(1)


def depth_loss(src: torch.Tensor, warped: torch.Tensor, tgt_as_src: torch.Tensor, depth: torch.Tensor,
               mask: torch.Tensor, w_smooth: float = 1e-3, alpha: float = 0.85) -> tuple[torch.Tensor, dict]:
    """Self-supervised depth loss L_d (eq. 11) with the auto-mask mu.

    Args:
        src: I_s; warped: I~_s (the target backward-warped into the source);
        tgt_as_src: I_t itself (the identity "warp" mu compares against);
        depth: predicted D_s; mask: where the loss applies (object & valid warp).
    Returns:
        (loss, stats) where stats has the photometric term and mu's share.
    """
    pe = photometric_error(src, warped, alpha)
    pe_id = photometric_error(src, tgt_as_src, alpha)
    mu = (pe < pe_id).to(pe.dtype) * mask
    photo = (mu * pe).sum() / mu.sum().clamp_min(1)
    sm = smoothness(depth, src, mask)
    return photo + w_smooth * sm, {"photometric": float(photo.detach()), "automask": float(mu.mean().detach()),
                                   "smoothness": float(sm.detach())}


def true_depth_loss(pred: torch.Tensor, true: torch.Tensor, mask: torch.Tensor, w_grad: float = 0.5,
                    scales: int = 4, ref: float = 3.0) -> tuple[torch.Tensor, dict]:
    """Supervised depth loss on a render's true depth (metric: the training camera fixes the scale).

    L1 on inverse depth (in units of ``ref``, the camera distance, so it is ~1) over the object, plus
    ``w_grad`` x the multi-scale gradient-matching term on the log-depth error (MiDaS): edges and slopes
    that the L1 term alone blurs.

    Args:
        pred, true: (B, 1, H, W) z-depth; mask: (B, 1, H, W) where ``true`` is valid (object pixels).
    Returns:
        (loss, stats): stats has "true_l1_inv", "true_grad" and "within5" (share of pixels within 5 %).
    """
    m = mask * (true > 0).to(mask.dtype)
    n = m.sum().clamp_min(1)
    safe = torch.where(m > 0, true, torch.ones_like(true))
    l1_inv = ((ref / pred.clamp_min(1e-3) - ref / safe).abs() * m).sum() / n
    r = (torch.log(pred.clamp_min(1e-3)) - torch.log(safe)) * m
    grad, mm = torch.zeros((), device=pred.device), m
    for s in range(scales):
        if s:
            r = torch.nn.functional.avg_pool2d(r, 2) * 4
            mm = torch.nn.functional.avg_pool2d(mm, 2) * 4
            r = r / mm.clamp_min(1)
            mm = (mm > 3.5).to(m.dtype)  # a coarse pixel counts when all four of its pixels do
            r = r * mm
        gx = (r[..., :, 1:] - r[..., :, :-1]).abs() * mm[..., :, 1:] * mm[..., :, :-1]
        gy = (r[..., 1:, :] - r[..., :-1, :]).abs() * mm[..., 1:, :] * mm[..., :-1, :]
        grad = grad + (gx.sum() + gy.sum()) / mm.sum().clamp_min(1)
    loss = l1_inv + w_grad * grad / scales
    with torch.no_grad():
        within = (((pred / safe - 1).abs() < 0.05).to(m.dtype) * m).sum() / n
    return loss, {"true_l1_inv": float(l1_inv.detach()), "true_grad": float(grad.detach() / scales),
                  "within5": float(within)}


def lsgan_d(real_logits: list[torch.Tensor], fake_logits: list[torch.Tensor]) -> torch.Tensor:
    """LSGAN discriminator loss (eq. 6): (D(real) - 1)^2 + D(fake)^2."""
    return sum(((r - 1) ** 2).mean() + (f**2).mean() for r, f in zip(real_logits, fake_logits))


def lsgan_g(fake_logits: list[torch.Tensor]) -> torch.Tensor:
    """LSGAN generator loss: (D(G) - 1)^2."""
    return sum(((f - 1) ** 2).mean() for f in fake_logits)


def bce_d(real_logits, fake_logits) -> torch.Tensor:
    """DCGAN discriminator loss (the ablation's "no LS" row)."""
    return sum(F.binary_cross_entropy_with_logits(r, torch.ones_like(r)) + F.binary_cross_entropy_with_logits(f, torch.zeros_like(f))
               for r, f in zip(real_logits, fake_logits))


def bce_g(fake_logits) -> torch.Tensor:
    return sum(F.binary_cross_entropy_with_logits(f, torch.ones_like(f)) for f in fake_logits)


def generator_loss(target: torch.Tensor, output: torch.Tensor, use_ssim: bool = True) -> torch.Tensor:
    """Eq. 7: [1 - SSIM] + L1 (SSIM dropped when the SL switch is off)."""
    loss = (output - target).abs().mean()
    if use_ssim:
        loss = loss + (1 - ssim_map(output, target)).mean()
    return loss


def feature_loss(real_feats: list[torch.Tensor], fake_feats: list[torch.Tensor]) -> torch.Tensor:
    """Perceptual term (eq. 8): mean squared distance between feature maps (real ones detached)."""
    return sum(F.mse_loss(f, r.detach()) for r, f in zip(real_feats, fake_feats)) / max(len(real_feats), 1)


def psnr(x: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
    mse = ((x - y) ** 2).mean(dim=(1, 2, 3)).clamp_min(1e-12)
    return -10 * torch.log10(mse)
