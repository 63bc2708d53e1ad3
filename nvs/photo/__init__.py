"""A user's photo -> the model's input: reading (``read``), background removal (``matte``, ``colour``),
framing (``frame``), and the one call that does all of it (``load_image``).

The matting net itself is ``nvs.models.matte``; its training data ``nvs.data.cutouts`` and
``nvs.data.backgrounds``; its trainer ``nvs.train_matte``.
"""

from .frame import FILL, borders_touched, frame_object
from .load import InputImage, load_image, load_sequence
from .matte import MATTE_METHODS, foreground, remove_background, resolve_matte
from .read import IMAGE_SUFFIXES, read_rgba

__all__ = ["FILL", "IMAGE_SUFFIXES", "InputImage", "MATTE_METHODS", "borders_touched", "foreground", "frame_object",
           "load_image", "load_sequence", "read_rgba", "remove_background", "resolve_matte"]
