"""Cameras: intrinsics, poses from azimuth/elevation, relative transforms.

The convention is written once in ``docs/camera.md``; in short:

* camera frame is OpenCV's: x right, y down, z forward (depth = z > 0);
* object frame: origin at the bounding-box centre, y up, the object's front
  faces +z, its left-right symmetry plane is x = 0, scaled so the bounding-box
  half-diagonal is 1 (the object lies inside the unit sphere);
* a pose ``T`` is world(object)-to-camera, 4x4: ``P_cam = R @ P_obj + t``;
* azimuth 0 / elevation 0 looks at the front from +z; azimuth turns the camera
  counter-clockwise seen from above (azimuth 90 puts it on +x); elevation
  raises it (positive y) looking down at the origin;
* pixel (u, v) = (column, row), pixel centres at integer coordinates, so the
  principal point of a W x H image is ((W-1)/2, (H-1)/2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import torch

from ..conventions import DEFAULT_DISTANCE, DEFAULT_FOV_DEG


def _as_tensor(x, dtype=None, device=None) -> torch.Tensor:
    """Float tensor; keeps a floating input's dtype unless one is given."""
    if isinstance(x, torch.Tensor):
        dtype = dtype or (x.dtype if x.is_floating_point() else torch.float32)
        return x.to(dtype=dtype, device=device if device is not None else x.device)
    return torch.as_tensor(x, dtype=dtype or torch.float32, device=device)


def intrinsics_from_fov(
    fov_deg: float,
    height: int,
    width: int | None = None,
    *,
    dtype: torch.dtype = torch.float32,
    device: torch.device | str | None = None,
) -> torch.Tensor:
    """Pinhole intrinsics for a vertical field of view.

    Args:
        fov_deg: vertical field of view in degrees, in (0, 180).
        height, width: image size in pixels (width defaults to height).

    Returns:
        K: (3, 3) with square pixels, fx = fy = (H/2) / tan(fov/2),
        principal point ((W-1)/2, (H-1)/2).
    """
    width = height if width is None else width
    if not 0.0 < float(fov_deg) < 180.0:
        raise ValueError(f"fov_deg must be in (0, 180), got {fov_deg}")
    if height <= 0 or width <= 0:
        raise ValueError(f"image size must be positive, got {height}x{width}")
    f = 0.5 * height / math.tan(math.radians(fov_deg) / 2.0)
    return torch.tensor(
        [[f, 0.0, (width - 1) / 2.0], [0.0, f, (height - 1) / 2.0], [0.0, 0.0, 1.0]],
        dtype=dtype,
        device=device,
    )


def scale_intrinsics(K: torch.Tensor, sx: float, sy: float | None = None) -> torch.Tensor:
    """Intrinsics of the same camera after resizing the image by (sx, sy).

    Pixel centres stay at integer coordinates: u' = (u + 0.5) * sx - 0.5.

    Args:
        K: (..., 3, 3).
    """
    sy = sx if sy is None else sy
    S = torch.tensor([[sx, 0.0, 0.5 * sx - 0.5], [0.0, sy, 0.5 * sy - 0.5], [0.0, 0.0, 1.0]],
                     dtype=K.dtype, device=K.device)
    return S @ K


def camera_center_from_angles(azimuth_deg, elevation_deg, distance=DEFAULT_DISTANCE) -> torch.Tensor:
    """Camera centre in the object frame.

    Args:
        azimuth_deg, elevation_deg: (B,) or scalars, degrees.
    Returns:
        (B, 3): distance * (cos(e) sin(a), sin(e), cos(e) cos(a)).
    """
    a = torch.deg2rad(_as_tensor(azimuth_deg).reshape(-1))
    e = torch.deg2rad(_as_tensor(elevation_deg).reshape(-1))
    a, e = torch.broadcast_tensors(a, e)
    d = _as_tensor(distance, dtype=a.dtype, device=a.device)
    return torch.stack([torch.cos(e) * torch.sin(a), torch.sin(e), torch.cos(e) * torch.cos(a)], -1) * d.reshape(-1, 1)


def look_at(center: torch.Tensor, target: torch.Tensor | None = None, up: Sequence[float] = (0.0, 1.0, 0.0)) -> torch.Tensor:
    """World-to-camera pose of a camera at ``center`` looking at ``target``.

    Args:
        center: (B, 3) camera centres in the world frame.
        target: (B, 3) or None (the origin).
        up: world up direction; the camera's -y axis is as close to it as possible.
    Returns:
        T: (B, 4, 4) with P_cam = T[:3, :3] @ P_world + T[:3, 3].
    """
    if center.ndim != 2 or center.shape[-1] != 3:
        raise ValueError(f"center must be (B, 3), got {tuple(center.shape)}")
    target = torch.zeros_like(center) if target is None else target.expand_as(center)
    up_t = torch.as_tensor(up, dtype=center.dtype, device=center.device).expand_as(center)
    z = torch.nn.functional.normalize(target - center, dim=-1)  # forward
    x = torch.linalg.cross(z, up_t)
    # Looking straight up/down: any right vector works; pick world x.
    degenerate = x.norm(dim=-1, keepdim=True) < 1e-8
    x = torch.where(degenerate, torch.tensor([1.0, 0.0, 0.0], dtype=center.dtype, device=center.device).expand_as(x), x)
    x = torch.nn.functional.normalize(x, dim=-1)  # right
    y = torch.linalg.cross(z, x)  # down
    R = torch.stack([x, y, z], dim=-2)
    t = -(R @ center.unsqueeze(-1)).squeeze(-1)
    T = torch.eye(4, dtype=center.dtype, device=center.device).repeat(center.shape[0], 1, 1)
    T[:, :3, :3] = R
    T[:, :3, 3] = t
    return T


def pose_from_angles(azimuth_deg, elevation_deg, distance=DEFAULT_DISTANCE) -> torch.Tensor:
    """World-to-camera pose on the viewing sphere, looking at the origin.

    Args:
        azimuth_deg, elevation_deg: (B,) or scalars, degrees.
        distance: camera distance to the origin (object units).
    Returns:
        (B, 4, 4).
    """
    return look_at(camera_center_from_angles(azimuth_deg, elevation_deg, distance))


def invert_pose(T: torch.Tensor) -> torch.Tensor:
    """Inverse of rigid transforms. T: (..., 4, 4) -> (..., 4, 4)."""
    R = T[..., :3, :3]
    t = T[..., :3, 3:]
    Rt = R.transpose(-1, -2)
    out = torch.zeros_like(T)
    out[..., :3, :3] = Rt
    out[..., :3, 3:] = -Rt @ t
    out[..., 3, 3] = 1.0
    return out


def relative_transform(T_source: torch.Tensor, T_target: torch.Tensor) -> torch.Tensor:
    """theta_{s->t} (paper eq. 2): maps source-camera points to target-camera points.

    Args:
        T_source, T_target: (..., 4, 4) world-to-camera poses.
    Returns:
        (..., 4, 4) = T_target @ T_source^-1.
    """
    return T_target @ invert_pose(T_source)


def camera_center(T: torch.Tensor) -> torch.Tensor:
    """Camera centre in the world frame. T: (..., 4, 4) -> (..., 3)."""
    R = T[..., :3, :3]
    t = T[..., :3, 3:]
    return (-R.transpose(-1, -2) @ t).squeeze(-1)


def reflection_matrix(normal: Sequence[float] | torch.Tensor = (1.0, 0.0, 0.0), *, dtype=torch.float32, device=None) -> torch.Tensor:
    """4x4 reflection across the plane through the origin with this normal.

    The default is the object's left-right symmetry plane x = 0.
    """
    n = torch.nn.functional.normalize(_as_tensor(normal, dtype=dtype, device=device).reshape(3), dim=0)
    M = torch.eye(4, dtype=dtype, device=device)
    M[:3, :3] -= 2.0 * torch.outer(n, n)
    return M


# 35 mm film's diagonal: a "35 mm equivalent" focal length (EXIF FocalLengthIn35mmFilm) is relative to it
FULL_FRAME_DIAGONAL_MM = math.hypot(36.0, 24.0)


@dataclass
class Camera:
    """Pinhole cameras, batched (the convention of docs/camera.md).

    K: (B, 3, 3) intrinsics in pixels; pose: (B, 4, 4) world(object)-to-camera; size: (H, W) of the image.
    The model's input and every orbit view is ``Camera.from_fov(40, S, azimuth, elevation)`` at distance 3;
    a photo's own camera comes from its EXIF focal length (``from_exif_focal``) and follows the photo through
    ``crop`` and ``scale`` into the model's frame.
    """

    K: torch.Tensor
    pose: torch.Tensor
    size: tuple[int, int]

    def __post_init__(self):
        if self.K.ndim != 3 or self.K.shape[-2:] != (3, 3) or self.pose.shape != (self.K.shape[0], 4, 4):
            raise ValueError(f"K must be (B, 3, 3) and pose (B, 4, 4), got {tuple(self.K.shape)}, {tuple(self.pose.shape)}")

    @classmethod
    def from_fov(cls, fov_deg: float = DEFAULT_FOV_DEG, size: int | tuple[int, int] = 64, azimuth=0.0,
                 elevation=0.0, distance=DEFAULT_DISTANCE, *, dtype=torch.float32, device=None) -> "Camera":
        """Cameras on the viewing sphere looking at the origin (``pose_from_angles``), vertical fov in degrees;
        azimuth / elevation: scalars or (B,)."""
        H, W = (size, size) if isinstance(size, int) else size
        pose = pose_from_angles(azimuth, elevation, distance).to(dtype=dtype, device=device)
        K = intrinsics_from_fov(fov_deg, H, W, dtype=dtype, device=device).expand(len(pose), 3, 3).clone()
        return cls(K, pose, (H, W))

    @classmethod
    def from_exif_focal(cls, focal_35mm: float, size: tuple[int, int], azimuth=0.0, elevation=0.0,
                        distance=DEFAULT_DISTANCE) -> "Camera":
        """A photo's camera from EXIF FocalLengthIn35mmFilm (mm): the image diagonal spans what 36 x 24 mm film
        would at that focal length. ``size``: (H, W) of the photo."""
        if not focal_35mm > 0:
            raise ValueError(f"focal length must be positive, got {focal_35mm}")
        H, W = size
        f = focal_35mm * math.hypot(W, H) / FULL_FRAME_DIAGONAL_MM
        pose = pose_from_angles(azimuth, elevation, distance)
        K = torch.tensor([[f, 0.0, (W - 1) / 2.0], [0.0, f, (H - 1) / 2.0], [0.0, 0.0, 1.0]]).expand(len(pose), 3, 3)
        return cls(K.clone(), pose, (H, W))

    @property
    def fov_deg(self) -> torch.Tensor:
        """(B,) vertical field of view in degrees."""
        return torch.rad2deg(2 * torch.atan(0.5 * self.size[0] / self.K[:, 1, 1]))

    def scale(self, s: float) -> "Camera":
        """The same cameras after resizing the image by ``s`` (``scale_intrinsics``: pixel centres kept)."""
        H, W = self.size
        return Camera(scale_intrinsics(self.K, s), self.pose, (round(H * s), round(W * s)))

    def crop(self, x0: float, y0: float, width: int, height: int) -> "Camera":
        """The same cameras seeing only the window whose top-left pixel is (x0, y0) (negative: padding)."""
        K = self.K.clone()
        K[:, 0, 2] -= x0
        K[:, 1, 2] -= y0
        return Camera(K, self.pose, (height, width))

    def relative_to(self, target: "Camera") -> torch.Tensor:
        """theta (B, 4, 4) from these cameras to ``target``'s (paper eq. 2)."""
        return relative_transform(self.pose, target.pose)

    def __len__(self) -> int:
        return self.K.shape[0]

    def __getitem__(self, i) -> "Camera":
        """A sub-batch (an int keeps the batch dimension)."""
        i = slice(i, i + 1) if isinstance(i, int) else i
        return Camera(self.K[i], self.pose[i], self.size)
