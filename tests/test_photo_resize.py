"""nvs.photo.resize.resize_linear against scikit-image's resize (order 1), the reference it replaces."""

import numpy as np
import pytest

from pc4novis.nvs.photo.resize import resize_linear


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("channels", [None, 1, 3, 4, 6])
def test_resize_linear_equals_scikit_image(dtype, channels):
    from skimage.transform import resize

    rng = np.random.default_rng(channels or 0)
    for _ in range(6):
        H, W = rng.integers(1, 200, 2)
        h, w = rng.integers(1, 260, 2)
        img = rng.random((H, W) if channels is None else (H, W, channels)).astype(dtype)
        for aa in (None, True, False):
            ref = resize(img, (h, w), order=1, anti_aliasing=aa)
            out = resize_linear(img, (h, w), aa)
            assert out.dtype == ref.dtype and out.shape == ref.shape
            np.testing.assert_allclose(out, ref, atol=2e-6)


def test_resize_linear_reference_values():
    # a 1-D ramp doubled: the output pixels' centres at -0.25, 0.25, 0.75, 1.25 of the input, mirrored past the edge
    out = resize_linear(np.array([[0.0, 1.0]]), (1, 4))
    np.testing.assert_allclose(out, [[0.25, 0.25, 0.75, 0.75]])
    # halved with smoothing (sigma 0.5): a constant stays constant
    np.testing.assert_allclose(resize_linear(np.full((8, 8, 3), 0.3, np.float32), (4, 4)), 0.3, atol=1e-6)
    with pytest.raises(ValueError):
        resize_linear(np.zeros((4, 4)), (0, 3))
