"""sandwall: discrete element lab tests of sand against structures.

The World and its walls (numpy views of the spheres' arrays), the configured lab tests
run as the command line runs them or stage by stage, and the run directories they
write read into numpy.
See docs/python.md.
"""

from ._sandwall import (  # noqa: F401  (the compiled part, re-exported)
    InputError,
    LabTest,
    Material,
    NormalModel,
    NumericalError,
    OedometerTest,
    RollingLimitRadius,
    Servo,
    TriaxialTest,
    Wall,
    WallHandle,
    WallShearTest,
    WallSurface,
    World,
    WorldSettings,
    __version__,
    commit,
    mesh_wall,
    plane_wall,
    profile_wall,
    saw_tooth_wall,
    stl_wall,
)
from .calibration import CalibrationError, calibrate  # noqa: F401
from .lab_test import check, lab_test, resume, run  # noqa: F401
from .own_test import OwnTest, own_test, prepare  # noqa: F401
from .run_directory import Run, RunState, read_run  # noqa: F401
from .units import degrees, radians  # noqa: F401
