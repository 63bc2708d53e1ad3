"""Camera geometry core (pure torch, batched). Convention: docs/camera.md."""

from .camera import (
    DEFAULT_DISTANCE,
    DEFAULT_FOV_DEG,
    Camera,
    camera_center,
    camera_center_from_angles,
    intrinsics_from_fov,
    invert_pose,
    look_at,
    pose_from_angles,
    reflection_matrix,
    relative_transform,
    scale_intrinsics,
)
from .depth import flow_field, normals_from_depth, pixel_grid, project, rotate_vectors, transform_points, unproject
from .warp import (
    CoarseView,
    Splat,
    backface_keep,
    backward_warp,
    coarse_view,
    coarse_view_multi,
    forward_warp,
    mirror_transform,
    splat,
    splat_reference,
)

__all__ = [name for name in dir() if not name.startswith("_")]
