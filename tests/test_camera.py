"""nvs.geometry.Camera: reference values, and it agrees with the functions it is built on."""

import math

import pytest
import torch

from pc4novis.nvs.geometry import Camera, intrinsics_from_fov, pose_from_angles, project, relative_transform

pytestmark = pytest.mark.isa  # float thresholds: run again with the narrowest CPU kernels (scripts/test.sh)


def test_from_fov_reference_values():
    c = Camera.from_fov(40.0, 64, azimuth=[0.0, 90.0], elevation=[10.0, 10.0])
    f = 32 / math.tan(math.radians(20))  # 87.9209
    assert len(c) == 2 and c.size == (64, 64)
    assert torch.allclose(c.K[1], torch.tensor([[f, 0, 31.5], [0, f, 31.5], [0, 0, 1.0]]))
    assert torch.allclose(c.fov_deg, torch.tensor([40.0, 40.0]))
    assert torch.equal(c.pose, pose_from_angles([0.0, 90.0], [10.0, 10.0]))
    assert torch.equal(c[1].pose, c.pose[1:]) and len(c[1]) == 1
    assert torch.equal(c[0].relative_to(c[1]), relative_transform(c.pose[:1], c.pose[1:]))
    with pytest.raises(ValueError):
        Camera(torch.eye(3), torch.eye(4), (8, 8))


def test_scale_and_crop_map_pixels_as_the_image_does():
    c = Camera.from_fov(40.0, (48, 64), azimuth=30.0, elevation=15.0)
    assert torch.allclose(c.scale(2.0).K[0], intrinsics_from_fov(40.0, 96, 128))  # pixel centres kept
    assert c.scale(0.5).size == (24, 32)
    pts = torch.tensor([[[0.3, -0.2, 3.1], [-0.4, 0.1, 2.7]]])  # camera-frame points
    uv = project(pts, c.K[0])[0]
    crop = c.crop(10, 5, 40, 30)
    assert crop.size == (30, 40)
    assert torch.allclose(project(pts, crop.K[0])[0], uv - torch.tensor([10.0, 5.0]), atol=1e-4)
    assert torch.allclose(crop.fov_deg, 2 * torch.rad2deg(torch.atan(15.0 / c.K[:, 1, 1])))  # 30 rows seen


def test_from_exif_focal():
    # a phone's 26 mm (35 mm equivalent) main camera, 4000 x 3000: about 69 degrees across the diagonal
    c = Camera.from_exif_focal(26.0, (3000, 4000))
    f = 26.0 * 5000 / math.hypot(36, 24)
    assert c.K[0, 0, 0].item() == pytest.approx(f, rel=1e-6) and c.K[0, 0, 2].item() == pytest.approx(1999.5)
    diag = 2 * math.degrees(math.atan(2500 / f))
    assert diag == pytest.approx(2 * math.degrees(math.atan(math.hypot(18, 12) / 26.0)), rel=1e-6)
    with pytest.raises(ValueError):
        Camera.from_exif_focal(0.0, (10, 10))
