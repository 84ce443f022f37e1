"""rtplan: deterministic real-time Frenet trajectory planner.

The planner, its configuration, CommonRoad loading and the closed-loop simulation come
from the extension module (`rtplan._rtplan`, the C++ code `rtplan sim` and `rtplan node`
run); `rtplan.campaign` runs many scenarios and configurations on a Dask cluster.
"""
from ._rtplan import *  # noqa: F401,F403  (the extension's classes and functions)
from ._rtplan import __version__, commonroad, sim  # noqa: F401
