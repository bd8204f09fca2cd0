"""anmpc: adaptive nonlinear model predictive control of a two-link planar arm,
with online parameter estimation and actuator fault detection."""

from . import config, plotting, scenario_file, scenarios, sweeps
from ._core import (
    ArmParams,
    CosineTrajectory,
    EstimateStatus,
    FaultKind,
    Mode,
    SampledTrajectory,
    SineSumTrajectory,
    StepInfo,
    StopPhase,
    StopReason,
    Trajectory,
    WaypointTrajectory,
    coriolis,
    inverse_dynamics,
    mass_matrix,
    regressor_joint1,
    regressor_joint2,
)
from .animation import animate
from .arm_model import ArmModel
from .config import ControllerConfig
from .controller import Controller
from .plant import Plant, PlantEffects
from .results import SimResult
from .robot import Robot
from .sensor import Encoder
from .sweeps import sweep
from .events import ActuatorFault, ParamChange, SensorFault
from .scenario import Scenario
from .simulation import simulate

from ._core import __version__

__all__ = [
    "ActuatorFault",
    "ArmModel",
    "ArmParams",
    "Controller",
    "Encoder",
    "ControllerConfig",
    "CosineTrajectory",
    "EstimateStatus",
    "FaultKind",
    "Mode",
    "ParamChange",
    "Plant",
    "PlantEffects",
    "SampledTrajectory",
    "Scenario",
    "SensorFault",
    "Robot",
    "SimResult",
    "SineSumTrajectory",
    "StepInfo",
    "StopPhase",
    "StopReason",
    "Trajectory",
    "WaypointTrajectory",
    "animate",
    "coriolis",
    "inverse_dynamics",
    "mass_matrix",
    "plotting",
    "regressor_joint1",
    "regressor_joint2",
    "scenario_file",
    "scenarios",
    "simulate",
    "sweep",
    "sweeps",
]
