"""
anmpc C++ core: arm model, plant, ANMPC controller and simulator
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArmParams', 'ChainKind', 'Controller', 'CoreArmModel', 'CoreConfig', 'CoreEncoderConfig', 'CorePlantEffects', 'CosineTrajectory', 'Differentiation', 'EstimateStatus', 'FaultKind', 'LawActuator', 'Mode', 'ModeFilter', 'ModeMethod', 'OnFault', 'OnLostTracking', 'OnPartial', 'Pairing', 'Plant', 'SampledTrajectory', 'SerialArm', 'SerialPlant', 'Sigmoid', 'SimulationSetup', 'SineSumTrajectory', 'StepInfo', 'StopCategory', 'StopPhase', 'StopReason', 'Trajectory', 'WaypointTrajectory', 'WindowEstimator3', 'WindowEstimator4', 'config_field_docs', 'config_fields', 'coriolis', 'default_max_log_bytes', 'inverse_dynamics', 'kinematic_filter', 'log_columns', 'mass_matrix', 'max_substeps', 'momentum_chain_config', 'momentum_rows', 'panda_table', 'regressor_joint1', 'regressor_joint2', 'run_serial_loop', 'serial_chain_defaults', 'simulate']
class CoreArmModel:
    """
    The arm's fixed part, as the core holds it (anmpc.ArmModel).
    """
    max_predicted_periods: typing.ClassVar[int] = 32
    max_torque_delay: typing.ClassVar[int] = 4
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def validation_error(self) -> str:
        """
        '' when valid, else 'field: rule'.
        """
    @property
    def actuator_lag(self) -> float:
        ...
    @actuator_lag.setter
    def actuator_lag(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def link1_length(self) -> float:
        ...
    @link1_length.setter
    def link1_length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def torque_delay(self) -> int:
        ...
    @torque_delay.setter
    def torque_delay(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class ArmParams:
    """
    Lumped parameters of the two-link arm (docs/design.md §1); immutable.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    @staticmethod
    def from_physical(m1: typing.SupportsFloat | typing.SupportsIndex, m2: typing.SupportsFloat | typing.SupportsIndex, l1: typing.SupportsFloat | typing.SupportsIndex, l2: typing.SupportsFloat | typing.SupportsIndex, lc1: typing.SupportsFloat | typing.SupportsIndex, lc2: typing.SupportsFloat | typing.SupportsIndex, I1: typing.SupportsFloat | typing.SupportsIndex, I2: typing.SupportsFloat | typing.SupportsIndex, mu1: typing.SupportsFloat | typing.SupportsIndex, mu2: typing.SupportsFloat | typing.SupportsIndex) -> ArmParams:
        ...
    @staticmethod
    def nominal() -> ArmParams:
        """
        Table II of the paper.
        """
    @staticmethod
    def payload() -> ArmParams:
        """
        With a 1 kg object gripped (section IV).
        """
    def __eq__(self, arg0: ArmParams) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self, c1: typing.SupportsFloat | typing.SupportsIndex, c2: typing.SupportsFloat | typing.SupportsIndex, c3: typing.SupportsFloat | typing.SupportsIndex, mu1: typing.SupportsFloat | typing.SupportsIndex, mu2: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __ne__(self, arg0: ArmParams) -> bool:
        ...
    def __reduce__(self) -> tuple[type, tuple[float, float, float, float, float]]:
        ...
    def __repr__(self) -> str:
        ...
    def to_array(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        (c1, c2, c3, mu1, mu2) as a numpy array.
        """
    @property
    def c1(self) -> float:
        ...
    @property
    def c2(self) -> float:
        ...
    @property
    def c3(self) -> float:
        ...
    @property
    def mu1(self) -> float:
        ...
    @property
    def mu2(self) -> float:
        ...
class CorePlantEffects:
    """
    Plain C++ plant effects; build them with anmpc.PlantEffects.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def validation_error(self) -> str:
        """
        Empty when valid, else 'field: rule (got value)'.
        """
    @property
    def actuator_lag(self) -> float:
        ...
    @actuator_lag.setter
    def actuator_lag(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def armature(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @armature.setter
    def armature(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def coulomb(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @coulomb.setter
    def coulomb(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @gravity.setter
    def gravity(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def gravity_direction(self) -> float:
        ...
    @gravity_direction.setter
    def gravity_direction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def torque_delay(self) -> int:
        ...
    @torque_delay.setter
    def torque_delay(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def torque_noise(self) -> float:
        ...
    @torque_noise.setter
    def torque_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Plant:
    """
    The simulated arm: zero-order-hold torque, RK4 with `substeps` per period, and a real
    arm's effects (none by default: the controller's own model).
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, params: ArmParams, dt: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex = 4, effects: CorePlantEffects = ...) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def acceleration(self, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    def reset(self, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    def set_fault_gains(self, h1: typing.SupportsFloat | typing.SupportsIndex, h2: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def set_params(self, params: ArmParams) -> None:
        ...
    def step(self, tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        """
        Advance one period under the command tau; returns the new state.
        """
    @property
    def applied_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The torque the joints received over the last period, its mean.
        """
    @property
    def dt(self) -> float:
        ...
    @property
    def fault_gains(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def params(self) -> ArmParams:
        """
        The plant's parameters now (a copy).
        """
    @property
    def state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @property
    def substeps(self) -> int:
        ...
    @property
    def time(self) -> float:
        ...
class Mode(enum.IntEnum):
    """
    What the supervisor chose in the last step (docs/design.md §7).
    """
    ANMPC: typing.ClassVar[Mode]
    EXCITATION: typing.ClassVar[Mode]
    SAFE_STOP: typing.ClassVar[Mode]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class StopReason(enum.IntEnum):
    """
    Why the controller is in SAFE_STOP (none: it is not).
    """
    actuator_fault: typing.ClassVar[StopReason]
    angle_beyond_limits: typing.ClassVar[StopReason]
    angle_out_of_range: typing.ClassVar[StopReason]
    desired_beyond_limits: typing.ClassVar[StopReason]
    excitation_beyond_limits: typing.ClassVar[StopReason]
    inactive: typing.ClassVar[StopReason]
    invalid_config: typing.ClassVar[StopReason]
    non_finite_desired: typing.ClassVar[StopReason]
    non_finite_measurement: typing.ClassVar[StopReason]
    non_finite_torque: typing.ClassVar[StopReason]
    none: typing.ClassVar[StopReason]
    time_not_advancing: typing.ClassVar[StopReason]
    tracking_lost: typing.ClassVar[StopReason]
    wrong_step: typing.ClassVar[StopReason]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class EstimateStatus(enum.IntEnum):
    """
    Whether a step produced a raw estimate, and why not.
    """
    filling: typing.ClassVar[EstimateStatus]
    ill_conditioned: typing.ClassVar[EstimateStatus]
    low_excitation: typing.ClassVar[EstimateStatus]
    low_torque: typing.ClassVar[EstimateStatus]
    non_finite: typing.ClassVar[EstimateStatus]
    ok: typing.ClassVar[EstimateStatus]
    stopped: typing.ClassVar[EstimateStatus]
    uncertain: typing.ClassVar[EstimateStatus]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class FaultKind(enum.IntEnum):
    none: typing.ClassVar[FaultKind]
    partial: typing.ClassVar[FaultKind]
    total: typing.ClassVar[FaultKind]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class Sigmoid(enum.Enum):
    bipolar: typing.ClassVar[Sigmoid]
    logistic: typing.ClassVar[Sigmoid]
    @classmethod
    def __new__(cls, value):
        ...
class Differentiation(enum.Enum):
    backward: typing.ClassVar[Differentiation]
    exact: typing.ClassVar[Differentiation]
    @classmethod
    def __new__(cls, value):
        ...
class ChainKind(enum.Enum):
    momentum: typing.ClassVar[ChainKind]
    paper: typing.ClassVar[ChainKind]
    @classmethod
    def __new__(cls, value):
        ...
class OnPartial(enum.Enum):
    compensate: typing.ClassVar[OnPartial]
    stop: typing.ClassVar[OnPartial]
    @classmethod
    def __new__(cls, value):
        ...
class LawActuator(enum.Enum):
    ignore: typing.ClassVar[LawActuator]
    predict: typing.ClassVar[LawActuator]
    @classmethod
    def __new__(cls, value):
        ...
class OnLostTracking(enum.Enum):
    excite: typing.ClassVar[OnLostTracking]
    stop: typing.ClassVar[OnLostTracking]
    @classmethod
    def __new__(cls, value):
        ...
class Pairing(enum.Enum):
    average: typing.ClassVar[Pairing]
    lag1: typing.ClassVar[Pairing]
    @classmethod
    def __new__(cls, value):
        ...
class OnFault(enum.Enum):
    stop_all: typing.ClassVar[OnFault]
    stop_faulted: typing.ClassVar[OnFault]
    @classmethod
    def __new__(cls, value):
        ...
class StopCategory(enum.Enum):
    controlled: typing.ClassVar[StopCategory]
    hold: typing.ClassVar[StopCategory]
    torque_off: typing.ClassVar[StopCategory]
    @classmethod
    def __new__(cls, value):
        ...
class StopPhase(enum.IntEnum):
    """
    Where a joint is in a safe stop (docs/design.md §7, "Stops").
    """
    braking: typing.ClassVar[StopPhase]
    holding: typing.ClassVar[StopPhase]
    none: typing.ClassVar[StopPhase]
    off: typing.ClassVar[StopPhase]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class ModeMethod(enum.Enum):
    exact: typing.ClassVar[ModeMethod]
    grid: typing.ClassVar[ModeMethod]
    @classmethod
    def __new__(cls, value):
        ...
class WindowEstimator4:
    """
    Exact solve of the last N regressor rows (docs/design.md §5).
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, tau_min: typing.SupportsFloat | typing.SupportsIndex = 1e-09, cond_max: typing.SupportsFloat | typing.SupportsIndex = 1e+18) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def push(self, row: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[1, 4]"], torque: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset(self) -> None:
        ...
    def solve(self) -> tuple[EstimateStatus, typing.Any]:
        """
        (status, estimate or None).
        """
class WindowEstimator3:
    """
    Exact solve of the last N regressor rows (docs/design.md §5).
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, tau_min: typing.SupportsFloat | typing.SupportsIndex = 1e-09, cond_max: typing.SupportsFloat | typing.SupportsIndex = 1e+18) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def push(self, row: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[1, 3]"], torque: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset(self) -> None:
        ...
    def solve(self) -> tuple[EstimateStatus, typing.Any]:
        """
        (status, estimate or None).
        """
class ModeFilter:
    """
    Histogram mode of the last `window` samples (docs/design.md §6).
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, window: typing.SupportsInt | typing.SupportsIndex = 200, min_fill: typing.SupportsInt | typing.SupportsIndex = 50, trim: typing.SupportsFloat | typing.SupportsIndex = 0.1, bins: typing.SupportsInt | typing.SupportsIndex = 8, levels: typing.SupportsInt | typing.SupportsIndex = 3, stride: typing.SupportsInt | typing.SupportsIndex = 1, phase: typing.SupportsInt | typing.SupportsIndex = 0, prior: typing.SupportsFloat | typing.SupportsIndex = 0.0, method: ModeMethod = ...) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def push(self, sample: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset(self, prior: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rebuilds(self) -> int:
        """
        Grid method: rebuilds of the grid since the last reset.
        """
    @property
    def size(self) -> int:
        ...
    @property
    def value(self) -> float:
        ...
class CoreConfig:
    """
    Plain C++ config; build it with anmpc.ControllerConfig.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def validation_error(self) -> str:
        """
        Empty when valid, else 'field: rule (got value)'.
        """
    @property
    def beta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        the sigmoid's width β per joint, (7)
        """
    @beta.setter
    def beta(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def chain(self) -> ChainKind:
        """
        the estimation and detection chain: paper or momentum (the real-sensor chain)
        """
    @chain.setter
    def chain(self, arg1: ChainKind) -> None:
        ...
    @property
    def cond_max(self) -> float:
        """
        the paper's estimator skips a window whose Hadamard proxy of cond() exceeds this
        """
    @cond_max.setter
    def cond_max(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def confirm_steps(self) -> int:
        """
        exceedances of V_i^s in a row before a flag
        """
    @confirm_steps.setter
    def confirm_steps(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def differentiation(self) -> Differentiation:
        """
        velocity and acceleration: backward differences (3), (4), or measured (step_exact)
        """
    @differentiation.setter
    def differentiation(self, arg1: Differentiation) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control period Δ
        """
    @dt.setter
    def dt(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def excitation_amplitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        A_i of the excitation τ_i = −A_i sin ωt, (19)
        """
    @excitation_amplitude.setter
    def excitation_amplitude(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def excitation_duration(self) -> float:
        """
        the excitation's least duration
        """
    @excitation_duration.setter
    def excitation_duration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def excitation_frequency(self) -> float:
        """
        ω of the excitation
        """
    @excitation_frequency.setter
    def excitation_frequency(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_horizon(self) -> float:
        """
        the law's horizon while the desired path is still (0: one horizon)
        """
    @hold_horizon.setter
    def hold_horizon(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon(self) -> int:
        """
        H: the law's prediction horizon (1 is the paper's, unstable)
        """
    @horizon.setter
    def horizon(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def law_actuator(self) -> LawActuator:
        """
        the model's actuator in the law: ignore, or predict the state through its delay and lag
        """
    @law_actuator.setter
    def law_actuator(self, arg1: LawActuator) -> None:
        ...
    @property
    def mode_bins(self) -> int:
        """
        bins per level of the mode's histogram
        """
    @mode_bins.setter
    def mode_bins(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mode_levels(self) -> int:
        """
        levels of refinement of the mode's histogram
        """
    @mode_levels.setter
    def mode_levels(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mode_method(self) -> ModeMethod:
        """
        exact (the paper's refinement) or grid (incremental counts)
        """
    @mode_method.setter
    def mode_method(self, arg1: ModeMethod) -> None:
        ...
    @property
    def mode_min_fill(self) -> int:
        """
        estimates a mode filter needs before it reports (until then its prior)
        """
    @mode_min_fill.setter
    def mode_min_fill(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mode_stride(self) -> int:
        """
        the mode is recomputed every this many estimates
        """
    @mode_stride.setter
    def mode_stride(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mode_trim(self) -> float:
        """
        quantile cut at each end of the mode filter's window
        """
    @mode_trim.setter
    def mode_trim(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mode_window(self) -> int:
        """
        N: the mode filter's window
        """
    @mode_window.setter
    def mode_window(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_armature_sd(self) -> float:
        """
        prior standard deviation of joint 2's rotor inertia (0: not in the model)
        """
    @momentum_armature_sd.setter
    def momentum_armature_sd(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_block(self) -> float:
        """
        the interval's granularity
        """
    @momentum_block.setter
    def momentum_block(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_change_floor(self) -> float:
        """
        a row's torque integral counts as at least this times its span
        """
    @momentum_change_floor.setter
    def momentum_change_floor(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_change_history(self) -> float:
        """
        time constant of the prediction error's usual level
        """
    @momentum_change_history.setter
    def momentum_change_history(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_change_ratio(self) -> float:
        """
        the prediction error must also be this many times its usual level
        """
    @momentum_change_ratio.setter
    def momentum_change_ratio(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_change_threshold(self) -> float:
        """
        relative RMS prediction error, on both joints, that restarts the fits
        """
    @momentum_change_threshold.setter
    def momentum_change_threshold(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_change_window(self) -> float:
        """
        time constant of the rows' prediction-error test (a change of the arm)
        """
    @momentum_change_window.setter
    def momentum_change_window(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_coulomb_sd(self) -> float:
        """
        prior standard deviation of each joint's Coulomb friction (0: not in the model)
        """
    @momentum_coulomb_sd.setter
    def momentum_coulomb_sd(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_coulomb_width(self) -> float:
        """
        width of the smooth sign of the velocity in the model's Coulomb friction
        """
    @momentum_coulomb_width.setter
    def momentum_coulomb_width(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_gravity_sd(self) -> float:
        """
        prior standard deviation of each of a tilted base's four gravity coefficients (0: not in the model)
        """
    @momentum_gravity_sd.setter
    def momentum_gravity_sd(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_max_relative_error(self) -> float:
        """
        largest relative standard error of an accepted parameter
        """
    @momentum_max_relative_error.setter
    def momentum_max_relative_error(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_memory(self) -> float:
        """
        time constant of the least squares' forgetting
        """
    @momentum_memory.setter
    def momentum_memory(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_min_pivot(self) -> float:
        """
        smallest Jacobi-scaled Cholesky pivot accepted
        """
    @momentum_min_pivot.setter
    def momentum_min_pivot(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_min_rows(self) -> float:
        """
        rows a fit needs after a (re)start
        """
    @momentum_min_rows.setter
    def momentum_min_rows(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_min_speed(self) -> float:
        """
        RMS row norm below which a fit is not trusted (a still arm)
        """
    @momentum_min_speed.setter
    def momentum_min_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_prior(self) -> float:
        """
        relative standard deviation of the initial estimate as the fits' prior (0: none)
        """
    @momentum_prior.setter
    def momentum_prior(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_span(self) -> float:
        """
        length of a momentum row's interval
        """
    @momentum_span.setter
    def momentum_span(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def momentum_velocity_bandwidth(self) -> float:
        """
        the kinematic filter's triple pole
        """
    @momentum_velocity_bandwidth.setter
    def momentum_velocity_bandwidth(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def on_fault(self) -> OnFault:
        """
        after a flag: stop_all (the stop `stop` says) or stop_faulted (the others hold)
        """
    @on_fault.setter
    def on_fault(self, arg1: OnFault) -> None:
        ...
    @property
    def on_lost_tracking(self) -> OnLostTracking:
        """
        lost tracking: excite (the paper's fallback) or stop (reason tracking_lost)
        """
    @on_lost_tracking.setter
    def on_lost_tracking(self, arg1: OnLostTracking) -> None:
        ...
    @property
    def on_partial(self) -> OnPartial:
        """
        a partial fault (residual detector): compensate (τ / ĥ) or stop
        """
    @on_partial.setter
    def on_partial(self, arg1: OnPartial) -> None:
        ...
    @property
    def pairing(self) -> Pairing:
        """
        which torque a window row is paired with (docs/design.md §5)
        """
    @pairing.setter
    def pairing(self, arg1: Pairing) -> None:
        ...
    @property
    def residual_bandwidth(self) -> float:
        """
        the momentum observer's gain K
        """
    @residual_bandwidth.setter
    def residual_bandwidth(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_confirm_time(self) -> float:
        """
        how long the test must hold before a flag
        """
    @residual_confirm_time.setter
    def residual_confirm_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_explained(self) -> float:
        """
        share of the joint's residual energy the fault must explain
        """
    @residual_explained.setter
    def residual_explained(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_friction_width(self) -> float:
        """
        the friction hypothesis' smooth-sign width (0: no such hypothesis)
        """
    @residual_friction_width.setter
    def residual_friction_width(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_min_torque(self) -> float:
        """
        filtered torque below which a joint is not tested
        """
    @residual_min_torque.setter
    def residual_min_torque(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_model_error(self) -> float:
        """
        the residual's expected spread grows by this times |τ|
        """
    @residual_model_error.setter
    def residual_model_error(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_noise(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        the residual's noise floor per joint
        """
    @residual_noise.setter
    def residual_noise(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def residual_noise_time(self) -> float:
        """
        time constant of the residual's measured noise level
        """
    @residual_noise_time.setter
    def residual_noise_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_partial_threshold(self) -> float:
        """
        a fitted gain below it is a fault
        """
    @residual_partial_threshold.setter
    def residual_partial_threshold(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_payload_margin(self) -> float:
        """
        the fault fit must leave this many times less energy than a payload or a friction change
        """
    @residual_payload_margin.setter
    def residual_payload_margin(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_quiet(self) -> float:
        """
        the other joint's residual mean square allowed, in units of its noise
        """
    @residual_quiet.setter
    def residual_quiet(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_ratio_agreement(self) -> float:
        """
        structural test: relative agreement of the fits' c2 and c3 ratios
        """
    @residual_ratio_agreement.setter
    def residual_ratio_agreement(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_refine_time(self) -> float:
        """
        time constant of the fault-size fit after a flag
        """
    @residual_refine_time.setter
    def residual_refine_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_refit_wait(self) -> float:
        """
        the longest the test waits for both re-fits after a restart of the fits
        """
    @residual_refit_wait.setter
    def residual_refit_wait(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_significance(self) -> float:
        """
        the fault fit's least mean square, in units of the noise
        """
    @residual_significance.setter
    def residual_significance(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_static_speed(self) -> float:
        """
        a joint slower than this is at rest for residual_static_torque
        """
    @residual_static_speed.setter
    def residual_static_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_static_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        per joint: the most unmodelled static forces (static friction, a tilted base's weight) may hold a joint at rest with; a residual within it is no fault there (0: none)
        """
    @residual_static_torque.setter
    def residual_static_torque(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def residual_total_threshold(self) -> float:
        """
        a fitted gain below it is a total fault
        """
    @residual_total_threshold.setter
    def residual_total_threshold(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_window(self) -> float:
        """
        time constant of the hypothesis test's weighting
        """
    @residual_window.setter
    def residual_window(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigmoid(self) -> Sigmoid:
        """
        the sigmoid of (7): bipolar (0 at zero error) or logistic
        """
    @sigmoid.setter
    def sigmoid(self, arg1: Sigmoid) -> None:
        ...
    @property
    def stop(self) -> StopCategory:
        """
        how a safe stop stops the working joints: torque_off, controlled or hold
        """
    @stop.setter
    def stop(self, arg1: StopCategory) -> None:
        ...
    @property
    def stop_deceleration(self) -> float:
        """
        a powered stop's deceleration to rest
        """
    @stop_deceleration.setter
    def stop_deceleration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        the time coefficient's largest value per joint, (7)
        """
    @t_max.setter
    def t_max(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def t_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        the time coefficient's smallest value per joint, (7)
        """
    @t_min.setter
    def t_min(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def tau_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        torque limit per joint (inf: none)
        """
    @tau_max.setter
    def tau_max(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def tau_min(self) -> float:
        """
        the paper's estimator skips a window whose torques are all below this
        """
    @tau_min.setter
    def tau_min(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        upper position limit per joint (inf: none)
        """
    @theta_max.setter
    def theta_max(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def theta_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        lower position limit per joint (−inf: none)
        """
    @theta_min.setter
    def theta_min(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def trip_error(self) -> float:
        """
        tracking lost when any error exceeds it
        """
    @trip_error.setter
    def trip_error(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def trip_velocity(self) -> float:
        """
        tracking lost when any velocity exceeds it (inf: off)
        """
    @trip_velocity.setter
    def trip_velocity(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_threshold(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        V_i^s: the paper's detector flags joint i when V_i exceeds it, (21)-(23)
        """
    @v_threshold.setter
    def v_threshold(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def velocity_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        velocity limit of the law's reference per joint (inf: none)
        """
    @velocity_max.setter
    def velocity_max(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class StepInfo:
    """
    What one controller step decided and saw (a snapshot).
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __reduce__(self) -> typing.Any:
        ...
    @property
    def estimate(self) -> ArmParams:
        """
        ArmParams the control law used.
        """
    @property
    def fault(self) -> tuple[bool, bool]:
        ...
    @property
    def fault_kind(self) -> tuple[FaultKind, FaultKind]:
        ...
    @property
    def h_hat(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Believed fault gain per joint (1: healthy).
        """
    @property
    def mode(self) -> Mode:
        ...
    @property
    def raw_p1(self) -> typing.Any:
        """
        Joint 1's raw estimate P1, None where this step produced none.
        """
    @property
    def raw_p2(self) -> typing.Any:
        """
        Joint 2's raw estimate P2, None where this step produced none.
        """
    @property
    def reason(self) -> StopReason:
        ...
    @property
    def reference(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The angle the law steered toward: the desired path as the limits govern it, or a stop's path; NaN where no law ran.
        """
    @property
    def residual(self) -> typing.Any:
        """
        Momentum residual per joint, N m (None under the paper chain).
        """
    @property
    def residual_spread(self) -> typing.Any:
        """
        The residual's expected spread per joint, N m: the residual test's unit (None under the paper chain).
        """
    @property
    def statistic(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The detector's statistic per joint; a joint is flagged above 1.
        """
    @property
    def status_p1(self) -> EstimateStatus:
        ...
    @property
    def status_p2(self) -> EstimateStatus:
        ...
    @property
    def stop_phase(self) -> tuple[StopPhase, StopPhase]:
        ...
    @property
    def tested_gain(self) -> typing.Any:
        """
        The gain the fault hypothesis fits per joint, NaN where the joint is not tested (None under the paper chain).
        """
    @property
    def v(self) -> typing.Any:
        """
        The paper chain's V per joint (None under the momentum chain).
        """
class Controller:
    """
    The real-time ANMPC controller (docs/design.md §2-§8, §10).
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, config: CoreConfig, initial_estimate: ArmParams, model: CoreArmModel = ...) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def activate(self, initial_estimate: ArmParams) -> None:
        """
        Starts from initial_estimate as a fresh controller would.
        """
    def configure(self, config: CoreConfig) -> None:
        """
        Replaces the config (not real-time); the controller is inactive after it, also when the
        config is refused (ValueError, the old config kept).
        """
    def deactivate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Latches SAFE_STOP (reason inactive) and returns the torque to leave on: (0, 0).
        """
    def reset(self) -> None:
        ...
    def step(self, t: typing.SupportsFloat | typing.SupportsIndex, theta: typing.Any, theta_des: typing.Any, theta_des_ahead: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        One control period; returns (tau1, tau2). theta_des_ahead is theta_s(t + H dt);
        each of theta, theta_des, theta_des_ahead is two real numbers.
        """
    def step_exact(self, t: typing.SupportsFloat | typing.SupportsIndex, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], theta_des: typing.Any, theta_des_ahead: typing.Any, acceleration: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    def update(self, t: typing.SupportsFloat | typing.SupportsIndex, theta: typing.Any, theta_des: typing.Any, theta_des_ahead: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        step() under the lifecycle's name.
        """
    @property
    def active(self) -> bool:
        """
        Activated and not deactivated since (a fault's SAFE_STOP is still active).
        """
    @property
    def estimate(self) -> ArmParams:
        """
        ArmParams used by the control law in the last step (a copy).
        """
    @property
    def fault(self) -> tuple[bool, bool]:
        ...
    @property
    def fault_kind(self) -> tuple[FaultKind, FaultKind]:
        ...
    @property
    def filtered_estimate(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        ...
    @property
    def h_hat(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Believed fault gain per joint (1: healthy).
        """
    @property
    def info(self) -> StepInfo:
        """
        The last step's outcome, as a snapshot.
        """
    @property
    def mode(self) -> Mode:
        ...
    @property
    def raw_estimate(self) -> tuple[typing.Any, typing.Any]:
        """
        (P1, P2) of the last step, each None when that step skipped it.
        """
    @property
    def reason(self) -> StopReason:
        ...
    @property
    def residual(self) -> typing.Any:
        """
        Momentum residual per joint, N m (None under the paper chain).
        """
    @property
    def statistic(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The detector's statistic per joint; a joint is flagged above 1.
        """
    @property
    def v(self) -> typing.Any:
        """
        The paper chain's V per joint (None under the momentum chain).
        """
class Trajectory:
    """
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __call__(self, t: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        theta_s(t) as (theta1, theta2).
        """
    def sample(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        theta_s at each time, shape (n, 2).
        """
class CosineTrajectory(Trajectory):
    """
    theta_s_i(t) = offset_i + A_i (1 - cos(2 pi f_i t)).
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, amplitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., frequency: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., offset: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ...) -> None:
        ...
    def __reduce__(self) -> tuple[type, tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]]]:
        ...
    @property
    def amplitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def frequency(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class SampledTrajectory(Trajectory):
    """
    Linear interpolation in (t, theta) samples, held outside their span.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], theta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    @property
    def t(self) -> list[float]:
        ...
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
class WaypointTrajectory(Trajectory):
    """
    Minimum-jerk moves from knot to knot, at rest at every knot; two equal knots make a rest.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], theta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    def __reduce__(self) -> tuple:
        ...
    @property
    def t(self) -> list[float]:
        ...
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
class SineSumTrajectory(Trajectory):
    """
    theta_s(t) = offset + r(t) sum_k A_k (sin(2 pi f_k t + phi_k) - sin phi_k), r a
    minimum-jerk ramp from 0 to 1 over ramp_time; tables of shape (sines, 2).
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, offset: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], amplitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], frequency: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], phase: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], ramp_time: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def __reduce__(self) -> tuple[type, tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], float]]:
        ...
    @property
    def amplitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def frequency(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def phase(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def ramp_time(self) -> float:
        ...
class CoreEncoderConfig:
    """
    Plain C++ sensor config; build it with anmpc.Encoder.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def validation_error(self) -> str:
        """
        Empty when valid, else 'field: rule (got value)'.
        """
    @property
    def counts_per_rev(self) -> float:
        ...
    @counts_per_rev.setter
    def counts_per_rev(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delay_periods(self) -> int:
        ...
    @delay_periods.setter
    def delay_periods(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_std(self) -> float:
        ...
    @noise_std.setter
    def noise_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class SimulationSetup:
    """
    Everything one run needs, by name; anmpc.Scenario builds it.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, *, steps: typing.SupportsInt | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex, plant_params: ArmParams, initial_estimate: ArmParams, model: CoreArmModel, controller: CoreConfig, sensor: CoreEncoderConfig, effects: CorePlantEffects, desired: Trajectory, param_changes: collections.abc.Sequence[tuple[typing.SupportsFloat | typing.SupportsIndex, ArmParams, typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] | None]], faults: collections.abc.Sequence[tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex]], sensor_faults: collections.abc.Sequence[tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex, str]], max_log_bytes: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def validation_error(self) -> str:
        """
        The rules of a scenario, checked in the core: '' when valid, else 'field: rule'.
        """
    @property
    def max_log_bytes(self) -> int:
        ...
    @max_log_bytes.setter
    def max_log_bytes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def steps(self) -> int:
        ...
    @steps.setter
    def steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class SerialArm:
    """
    Any serial arm's regressors and dynamics (anmpc/serial_arm.hpp), 1 to 8 joints: each joint's pose in its parent's at q = 0, its unit axis, whether it slides, and gravity.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, rotations: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]], translations: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]], axes: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]], prismatic: collections.abc.Sequence[bool], gravity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def acceleration(self, parameters: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        M(q)^-1 (tau - C(q, v) v - g(q)): the joints' acceleration, friction already in tau (physical parameters: Robot.is_physical).
        """
    def gravity_regressor(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Y_g with Y_g @ parameters = g(q).
        """
    def kinetic_gradient_regressor(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        dT/dq as a regressor, exact (no finite differences).
        """
    def mass_matrix(self, parameters: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        M(q), rotor inertia included.
        """
    def momentum_regressor(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Y_p with Y_p @ parameters = M(q) v.
        """
    def momentum_rows(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> tuple:
        """
        (momentum, gravity, kinetic gradient) regressors on one kinematics pass, as the n-joint chain takes them.
        """
    def rigid_torque(self, parameters: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        M(q) a + C(q, v) v + g(q), rotor inertia included, friction left out.
        """
    def torque_regressor(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], coulomb_width: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Y with Y @ parameters = the joint torques of motion (q, v, a), gravity included.
        """
    @property
    def dof(self) -> int:
        ...
class SerialPlant:
    """
    Any serial arm, simulated (anmpc/serial_plant.hpp): the arm's true parameters, RK4 over substeps, the two-link plant's actuator line and stiction.
    """
    @staticmethod
    def __new__(type, *args, **kwargs):
        """
        Create and return a new object.  See help(type) for accurate signature.
        """
    def __init__(self, arm: SerialArm, parameters: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex = 4, actuator_lag: typing.SupportsFloat | typing.SupportsIndex = 0.0, torque_delay: typing.SupportsInt | typing.SupportsIndex = 0, torque_noise: typing.SupportsFloat | typing.SupportsIndex = 0.0, torque_limit: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __reduce__(self) -> typing.Any:
        ...
    def reset(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], time: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Starts at (q, v); a joint at rest starts held by its Coulomb friction.
        """
    def set_fault_gains(self, gains: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        """
        Each actuator's gain h from now on.
        """
    def set_parameters(self, parameters: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        """
        A change of the arm from now on (a payload gripped or released).
        """
    def step(self, tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        """
        One control period under the command tau.
        """
    @property
    def applied_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The torque the joints received over the last period, its mean.
        """
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def time(self) -> float:
        ...
    @property
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
def coriolis(params: ArmParams, theta2: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    ...
def inverse_dynamics(params: ArmParams, theta2: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], acceleration: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    M(theta) acc + phi + psi: the joint torque that produces `acceleration`.
    """
def kinematic_filter(theta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], bandwidth: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    The kinematic filter over sampled angles: columns theta1, theta2, v1, v2, a1, a2.
    """
def mass_matrix(params: ArmParams, theta2: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
    ...
def momentum_chain_config() -> CoreConfig:
    """
    The momentum chain's core config (anmpc.ControllerConfig.momentum_chain() makes the same).
    """
def momentum_rows(theta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], torque: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], dt: typing.SupportsFloat | typing.SupportsIndex, span: typing.SupportsFloat | typing.SupportsIndex = 0.2, block: typing.SupportsFloat | typing.SupportsIndex = 0.01, coulomb_width: typing.SupportsFloat | typing.SupportsIndex = 0.05) -> tuple:
    """
    The momentum regressor's rows over sampled motion (for tests and studies of the method).
    """
def panda_table() -> dict:
    """
    The C++ core's built-in Franka Panda (anmpc/panda_arm.hpp): its SerialArm, parameters, torque and joint limits, as a dict.
    """
def regressor_joint1(theta2: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], acceleration: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[1, 4]"]:
    """
    D1 of (14).
    """
def regressor_joint2(theta2: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], acceleration: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[1, 3]"]:
    """
    D2 of (17).
    """
def run_serial_loop(plant: SerialPlant, model: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], config: CoreConfig, desired: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], desired_ahead: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], counts_per_rev: typing.SupportsFloat | typing.SupportsIndex = 0.0, torque_limit: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, events: collections.abc.Sequence[tuple[typing.SupportsInt | typing.SupportsIndex, bool, typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]]] = [], noise_floor: typing.SupportsFloat | typing.SupportsIndex = 0.004, payload_window: typing.SupportsFloat | typing.SupportsIndex = 0.3, payload_mass: typing.SupportsFloat | typing.SupportsIndex = 3.0, payload_radius: typing.SupportsFloat | typing.SupportsIndex = 0.1, actuator_lag: typing.SupportsFloat | typing.SupportsIndex = 0.0, torque_delay: typing.SupportsInt | typing.SupportsIndex = 0) -> dict:
    """
    The n-joint chain (anmpc/serial_chain.hpp) in closed loop with `plant` from its state, one period per row of `desired` (and `desired_ahead`, a horizon on); `model`: the arm as the chain knows it; `config`: the two-link controller's (its per-joint pairs one value each); events: (period, changes_arm, parameters or gains); actuator_lag [s], torque_delay [periods]: the actuator as the chain knows it (config.law_actuator: whether its law predicts through it). Returns the log as arrays, per period and joint.
    """
def serial_chain_defaults() -> dict:
    """
    The n-joint chain's defaults that differ from the two-link controller's (anmpc/serial_chain.hpp): horizon [periods], t_max [s], law_actuator.
    """
def simulate(setup: SimulationSetup) -> dict:
    """
    The whole run of a SimulationSetup -> dict of arrays (the GIL released).
    Low-level; use anmpc.simulate(Scenario).
    """
__version__: str = '0.2.0'
config_field_docs: tuple = (('dt', 's', 'must be finite and > 0', 'control period Δ'), ('horizon', 'periods', 'must be >= 1', "H: the law's prediction horizon (1 is the paper's, unstable)"), ('t_min', 's', 'must be finite and >= 0', "the time coefficient's smallest value per joint, (7)"), ('t_max', 's', 'must be finite and >= t_min', "the time coefficient's largest value per joint, (7)"), ('beta', 'rad', 'must be finite and > 0', "the sigmoid's width β per joint, (7)"), ('sigmoid', '', 'must be one of its names', 'the sigmoid of (7): bipolar (0 at zero error) or logistic'), ('differentiation', '', 'must be one of its names', 'velocity and acceleration: backward differences (3), (4), or measured (step_exact)'), ('pairing', '', 'must be one of its names', 'which torque a window row is paired with (docs/design.md §5)'), ('tau_min', 'N m', 'must be finite and >= 0', "the paper's estimator skips a window whose torques are all below this"), ('cond_max', '', 'must be >= 1', "the paper's estimator skips a window whose Hadamard proxy of cond() exceeds this"), ('mode_window', 'estimates', 'must be in [1, 1000000]', "N: the mode filter's window"), ('mode_min_fill', 'estimates', 'must be in [1, mode_window]', 'estimates a mode filter needs before it reports (until then its prior)'), ('mode_trim', '', 'must be in [0, 0.5)', "quantile cut at each end of the mode filter's window"), ('mode_bins', '', 'must be in [1, 1024]', "bins per level of the mode's histogram"), ('mode_levels', '', 'must be in [1, 16]', "levels of refinement of the mode's histogram"), ('mode_stride', 'estimates', 'must be in [1, mode_window]', 'the mode is recomputed every this many estimates'), ('mode_method', '', 'must be one of its names', "exact (the paper's refinement) or grid (incremental counts)"), ('v_threshold', '', 'must be finite and > 0', "V_i^s: the paper's detector flags joint i when V_i exceeds it, (21)-(23)"), ('confirm_steps', 'periods', 'must be >= 1', 'exceedances of V_i^s in a row before a flag'), ('on_fault', '', 'must be one of its names', 'after a flag: stop_all (the stop `stop` says) or stop_faulted (the others hold)'), ('trip_error', 'rad', 'must be > 0 (inf for none)', 'tracking lost when any error exceeds it'), ('trip_velocity', 'rad/s', 'must be > 0 (inf for none)', 'tracking lost when any velocity exceeds it (inf: off)'), ('excitation_amplitude', 'N m', 'must be finite', 'A_i of the excitation τ_i = −A_i sin ωt, (19)'), ('excitation_frequency', 'rad/s', 'must be finite', 'ω of the excitation'), ('excitation_duration', 's', 'must be finite and >= 0', "the excitation's least duration"), ('on_lost_tracking', '', 'must be one of its names', "lost tracking: excite (the paper's fallback) or stop (reason tracking_lost)"), ('tau_max', 'N m', 'must be > 0 (inf for none)', 'torque limit per joint (inf: none)'), ('theta_min', 'rad', 'must be a number or -inf', 'lower position limit per joint (−inf: none)'), ('theta_max', 'rad', 'must be > theta_min (inf for none)', 'upper position limit per joint (inf: none)'), ('velocity_max', 'rad/s', 'must be > 0 (inf for none)', "velocity limit of the law's reference per joint (inf: none)"), ('stop', '', 'must be one of its names', 'how a safe stop stops the working joints: torque_off, controlled or hold'), ('stop_deceleration', 'rad/s²', 'must be finite and > 0', "a powered stop's deceleration to rest"), ('hold_horizon', 's', 'must be finite and >= 0', "the law's horizon while the desired path is still (0: one horizon)"), ('law_actuator', '', 'must be one of its names', "the model's actuator in the law: ignore, or predict the state through its delay and lag"), ('chain', '', 'must be one of its names', 'the estimation and detection chain: paper or momentum (the real-sensor chain)'), ('on_partial', '', 'must be one of its names', 'a partial fault (residual detector): compensate (τ / ĥ) or stop'), ('momentum_velocity_bandwidth', 'rad/s', 'must be finite, > 0 and below 20 / dt', "the kinematic filter's triple pole"), ('momentum_block', 's', 'must be finite and >= dt', "the interval's granularity"), ('momentum_span', 's', "must be finite, >= momentum_block and <= 64 blocks (a build's ANMPC_STATIC_MOMENTUM_BLOCKS)", "length of a momentum row's interval"), ('momentum_memory', 's', 'must be finite and > 0', "time constant of the least squares' forgetting"), ('momentum_min_pivot', '', 'must be in (0, 1)', 'smallest Jacobi-scaled Cholesky pivot accepted'), ('momentum_max_relative_error', '', 'must be finite and > 0', 'largest relative standard error of an accepted parameter'), ('momentum_min_speed', 'rad/s', 'must be finite and >= 0', 'RMS row norm below which a fit is not trusted (a still arm)'), ('momentum_min_rows', 's', 'must be finite and >= 0', 'rows a fit needs after a (re)start'), ('momentum_change_window', 's', 'must be finite and > 0', "time constant of the rows' prediction-error test (a change of the arm)"), ('momentum_change_threshold', '', 'must be finite and > 0', 'relative RMS prediction error, on both joints, that restarts the fits'), ('momentum_change_floor', 'N m', 'must be finite and >= 0', "a row's torque integral counts as at least this times its span"), ('momentum_change_ratio', '', 'must be finite and >= 1', 'the prediction error must also be this many times its usual level'), ('momentum_change_history', 's', 'must be finite and > 0', "time constant of the prediction error's usual level"), ('momentum_prior', '', 'must be finite and >= 0', "relative standard deviation of the initial estimate as the fits' prior (0: none)"), ('momentum_armature_sd', 'kg m²', 'must be finite and >= 0', "prior standard deviation of joint 2's rotor inertia (0: not in the model)"), ('momentum_gravity_sd', 'N m', 'must be finite and >= 0', "prior standard deviation of each of a tilted base's four gravity coefficients (0: not in the model)"), ('momentum_coulomb_sd', 'N m', 'must be finite and >= 0', "prior standard deviation of each joint's Coulomb friction (0: not in the model)"), ('momentum_coulomb_width', 'rad/s', 'must be finite and > 0', "width of the smooth sign of the velocity in the model's Coulomb friction"), ('residual_bandwidth', '1/s', 'must be finite and > 0', "the momentum observer's gain K"), ('residual_window', 's', 'must be finite and > 0', "time constant of the hypothesis test's weighting"), ('residual_confirm_time', 's', 'must be finite and >= 0', 'how long the test must hold before a flag'), ('residual_partial_threshold', '', 'must be in (0, 1)', 'a fitted gain below it is a fault'), ('residual_total_threshold', '', 'must be in [0, residual_partial_threshold]', 'a fitted gain below it is a total fault'), ('residual_min_torque', 'N m', 'must be finite and >= 0', 'filtered torque below which a joint is not tested'), ('residual_noise', 'N m', 'must be finite and > 0', "the residual's noise floor per joint"), ('residual_noise_time', 's', 'must be finite and > 0', "time constant of the residual's measured noise level"), ('residual_model_error', '', 'must be finite and >= 0', "the residual's expected spread grows by this times |τ|"), ('residual_significance', '', 'must be finite and >= 0', "the fault fit's least mean square, in units of the noise"), ('residual_explained', '', 'must be in [0, 1]', "share of the joint's residual energy the fault must explain"), ('residual_quiet', '', 'must be finite and > 0', "the other joint's residual mean square allowed, in units of its noise"), ('residual_payload_margin', '', 'must be finite and >= 1', 'the fault fit must leave this many times less energy than a payload or a friction change'), ('residual_friction_width', 'rad/s', 'must be finite and >= 0', "the friction hypothesis' smooth-sign width (0: no such hypothesis)"), ('residual_static_torque', 'N m', 'must be finite and >= 0', "per joint: the most unmodelled static forces (static friction, a tilted base's weight) may hold a joint at rest with; a residual within it is no fault there (0: none)"), ('residual_static_speed', 'rad/s', 'must be finite and >= 0', 'a joint slower than this is at rest for residual_static_torque'), ('residual_refine_time', 's', 'must be finite and > 0', 'time constant of the fault-size fit after a flag'), ('residual_refit_wait', 's', 'must be finite and >= 0', 'the longest the test waits for both re-fits after a restart of the fits'), ('residual_ratio_agreement', '', 'must be finite and > 0', "structural test: relative agreement of the fits' c2 and c3 ratios"))
config_fields: tuple = ('dt', 'horizon', 't_min', 't_max', 'beta', 'sigmoid', 'differentiation', 'pairing', 'tau_min', 'cond_max', 'mode_window', 'mode_min_fill', 'mode_trim', 'mode_bins', 'mode_levels', 'mode_stride', 'mode_method', 'v_threshold', 'confirm_steps', 'on_fault', 'trip_error', 'trip_velocity', 'excitation_amplitude', 'excitation_frequency', 'excitation_duration', 'on_lost_tracking', 'tau_max', 'theta_min', 'theta_max', 'velocity_max', 'stop', 'stop_deceleration', 'hold_horizon', 'law_actuator', 'chain', 'on_partial', 'momentum_velocity_bandwidth', 'momentum_block', 'momentum_span', 'momentum_memory', 'momentum_min_pivot', 'momentum_max_relative_error', 'momentum_min_speed', 'momentum_min_rows', 'momentum_change_window', 'momentum_change_threshold', 'momentum_change_floor', 'momentum_change_ratio', 'momentum_change_history', 'momentum_prior', 'momentum_armature_sd', 'momentum_gravity_sd', 'momentum_coulomb_sd', 'momentum_coulomb_width', 'residual_bandwidth', 'residual_window', 'residual_confirm_time', 'residual_partial_threshold', 'residual_total_threshold', 'residual_min_torque', 'residual_noise', 'residual_noise_time', 'residual_model_error', 'residual_significance', 'residual_explained', 'residual_quiet', 'residual_payload_margin', 'residual_friction_width', 'residual_static_torque', 'residual_static_speed', 'residual_refine_time', 'residual_refit_wait', 'residual_ratio_agreement')
default_max_log_bytes: int = 4294967296
log_columns: tuple = (('t', 1, 'every_chain'), ('theta', 2, 'every_chain'), ('theta_measured', 2, 'every_chain'), ('theta_des', 2, 'every_chain'), ('velocity', 2, 'every_chain'), ('tau', 2, 'every_chain'), ('tau_applied', 2, 'every_chain'), ('estimate', 5, 'every_chain'), ('armature2', 1, 'every_chain'), ('gravity', 4, 'every_chain'), ('coulomb', 2, 'every_chain'), ('true_params', 5, 'every_chain'), ('gains', 2, 'every_chain'), ('v', 2, 'paper'), ('raw_p1', 4, 'every_chain'), ('raw_p2', 3, 'every_chain'), ('statistic', 2, 'every_chain'), ('h_hat', 2, 'every_chain'), ('residual', 2, 'momentum'), ('residual_spread', 2, 'momentum'), ('tested_gain', 2, 'momentum'), ('fault', 2, 'every_chain'), ('fault_kind', 2, 'every_chain'), ('mode', 1, 'every_chain'), ('reason', 1, 'every_chain'))
max_substeps: int = 10000
