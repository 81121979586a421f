"""Multi-objective bee-colony (IMOABC) path planning and optimisation, from Rust."""

from ._pyimoabc import __version__

__all__ = ["__version__"]
