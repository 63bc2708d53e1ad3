"""pc4novis: novel view synthesis from single images via point cloud transformation."""

__version__ = "0.1.0"
