"""PolycubeLayout: VTK filters that turn a polycube into a coarse quad layout.

    from polycubelayout import vtkPolycubeExtract
"""
from .PolycubeLayoutFilters import *  # noqa: F401,F403
