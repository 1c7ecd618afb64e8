"""meshlap: discrete Laplacians on triangle meshes.

Layers, bottom to top: ``mesh``, ``datasets``, ``shapes`` bring meshes in; ``operators`` and
``curvature`` are the math; ``spectral``, ``smoothing``, ``noise``, ``metrics``, ``denoise`` build
on the operators; ``render`` and ``cli`` sit on top. The math never imports ``render``.
"""

__version__ = "0.1.0"
