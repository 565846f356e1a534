"""Type stubs of the compiled module `bladerow` (python/src/*.cpp; issue 17).

Conventions: lengths in semichords b; k = omega b / V; h/b positive down, alpha nose up about
the elastic axis a (semichords aft of mid-chord); beta_r = 2 pi r / N; gamma =
(omega0/omega)^2, i/sqrt(gamma) = mu_bar + i nu_bar, mu_bar > 0 unstable; V_F/(b omega0) =
nu_bar_F / k_F (Kaza & Kielb 1981, eq. 13). Complex arrays are complex128.
"""
from typing import Callable, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
COEFFICIENTS: Tuple[str, str, str, str, str, str]

FloatArray = npt.NDArray[np.float64]
ComplexArray = npt.NDArray[np.complex128]
ArrayLike = npt.ArrayLike

class SingularSystemError(ArithmeticError): ...

class BladeProperties:
    mu: float
    r_alpha: float
    x_alpha: float
    a: float
    omega_h: float
    omega_alpha: float
    zeta_h: float
    zeta_alpha: float
    def __init__(self, mu: float = 1.0, r_alpha: float = 0.5, x_alpha: float = 0.0,
                 a: float = 0.0, omega_h: float = 1.0, omega_alpha: float = 1.0,
                 zeta_h: float = 0.0, zeta_alpha: float = 0.0) -> None: ...
    @staticmethod
    def from_dict(fields: dict) -> BladeProperties: ...
    def to_dict(self) -> dict: ...
    def validate(self) -> None: ...
    def moved_to_axis(self, a: float) -> BladeProperties: ...

class BladeRow:
    omega0: Optional[float]
    def __init__(self, blades: Sequence[BladeProperties], dof: str = "coupled",
                 omega0: Optional[float] = None) -> None: ...
    @property
    def blades(self) -> list[BladeProperties]: ...
    @property
    def dof(self) -> str: ...  # "coupled" | "torsion-only" | "bending-only"
    def __len__(self) -> int: ...
    def field(self, name: str) -> FloatArray: ...
    def with_values(self, field: str, values: Sequence[float]) -> BladeRow: ...
    def reference_frequency(self) -> float: ...
    def is_tuned(self) -> bool: ...
    def validate(self) -> None: ...

def tuned_row(blades: int, blade: BladeProperties, dof: str = "coupled") -> BladeRow: ...
def row_from_arrays(fields: dict, dof: str = "coupled", omega0: Optional[float] = None,
                    base: BladeProperties = ...) -> BladeRow: ...
def alternating_deviations(blades: int, delta: float) -> FloatArray: ...
def random_normal_deviations(blades: int, sigma: float, seed: int) -> FloatArray: ...
def rogue_blade_deviations(blades: int, blade: int, delta: float) -> FloatArray: ...
def apply_deviations(row: BladeRow, field: str, deviations: ArrayLike,
                     scale: str = "relative") -> BladeRow: ...
def mistune(row: BladeRow, kind: str, field: str = "omega_alpha", level: float = 0.0,
            seed: int = 0, blade: int = 0, scale: str = "relative") -> BladeRow: ...

class CascadeGeometry:
    gap_chord: float
    stagger: float  # rad
    def __init__(self, gap_chord: float = 1.0, stagger: Optional[float] = None,
                 stagger_deg: Optional[float] = None) -> None: ...

def cascade_coefficients(geometry: CascadeGeometry, k: ArrayLike, beta: ArrayLike,
                         elastic_axis: float = 0.0, terms: int = 0) -> ComplexArray: ...
def cascade_coefficients_all(geometry: CascadeGeometry, k: float | ArrayLike, blades: int,
                             elastic_axis: float = 0.0, terms: int = 0) -> ComplexArray: ...
def steady_lift_slope(geometry: CascadeGeometry, terms: int = 0) -> float: ...

class Problem:
    row: BladeRow
    k_range: Tuple[float, float, int]
    band: Tuple[float, float, int]
    def __init__(self, row: BladeRow, geometry: Optional[CascadeGeometry] = None,
                 tables: Optional[Callable[[float], ComplexArray]] = None,
                 k_range: Tuple[float, float, int] = (0.05, 3.0, 60),
                 band: Tuple[float, float, int] = (0.9, 1.1, 201),
                 spacing: str = "logarithmic", terms: int = 0,
                 mach: float = 0.0) -> None: ...
    @property
    def aero(self) -> str: ...  # "whitehead" | "subsonic" | the tables' name
    @property
    def mach(self) -> Optional[float]: ...  # 0 for Whitehead, M for subsonic, None for tables
    @property
    def aero_evaluations(self) -> int: ...
    def validate(self) -> None: ...

class Summary:
    @property
    def status(self) -> str: ...  # converged | not-converged | uncertified | invalid-input | ...
    @property
    def message(self) -> str: ...
    @property
    def requested(self) -> str: ...
    @property
    def method(self) -> str: ...
    @property
    def path(self) -> str: ...
    @property
    def reason(self) -> str: ...
    @property
    def seconds(self) -> float: ...
    @property
    def usable(self) -> bool: ...
    def is_solution_usable(self) -> bool: ...
    def brief_report(self) -> str: ...

class FlutterCrossing:
    branch: int
    direction: str
    k: float
    nu_bar: float
    speed: float
    mu_bar: float
    k_uncertainty: float
    gamma: complex
    converged: bool
    iterations: int
    bracket: Tuple[float, float]
    dominant_r: int
    dominant_phases: list[Tuple[int, float, float]]
    blades: ComplexArray  # (N, 2) view

class RootLocus:
    k: FloatArray
    branches: int
    gamma: ComplexArray  # (len(k), branches)
    mu_bar: FloatArray
    nu_bar: FloatArray

class FlutterSummary:
    status: str
    k_min: float
    k_max: float
    blades: int
    branches: int
    path: str
    groups: int
    all_branches: bool
    certified: bool
    uncertified_solves: int
    crossings: list[FlutterCrossing]
    critical: Optional[FlutterCrossing]
    unstable_at_k_max: list[int]
    locus_points: int
    eigen_solves: int
    local_solves: int
    aero_evaluations: int
    locus: Optional[RootLocus]
    def brief_report(self) -> str: ...
    def full_report(self) -> str: ...

class FlutterResult(Summary):
    search: Optional[FlutterSummary]  # None when no search ran (the call failed first)
    flutter_speed: Optional[float]

class MatchedSearch:
    mach: float
    flutter_speed: Optional[float]
    k: float
    residual: float

class MatchedFlutterResult(Summary):
    matched: bool
    mach: float
    flutter_speed: float
    k: float
    speed_of_sound: float
    jump: bool
    speed_below: float
    searches: list[MatchedSearch]
    flutter: FlutterResult

class ModesResult(Summary):
    k: float
    count: int
    gamma: ComplexArray  # (n,)
    mu_bar: FloatArray
    nu_bar: FloatArray
    dominant_r: npt.NDArray[np.int64]
    blades: ComplexArray  # (n, N, 2)
    waves: ComplexArray  # (n, N, 2)
    wave_content: FloatArray  # (n, N)
    fast_report: str

class ResponseResult(Summary):
    k: float
    omega_ratio: float
    gamma: complex
    blades: ComplexArray  # (N, 2) view, base = this result
    waves: ComplexArray
    fast_report: str

class SweepResult(Summary):
    k: float
    omega_ratio: FloatArray
    blades: ComplexArray  # (n_omega, N, 2)
    fast_report: str

def solve_flutter(problem: Problem, method: str = "automatic", keep_locus: bool = False,
                  mu_tolerance: float = 1e-10) -> FlutterResult: ...
def solve_matched_flutter(problem: Problem, speed_of_sound: float, mach_max: float = 0.9,
                          tolerance: float = 1e-6, max_searches: int = 40,
                          method: str = "automatic") -> MatchedFlutterResult: ...
def solve_all_modes(problem: Problem, k: float, method: str = "automatic") -> ModesResult: ...
def solve_least_stable(problem: Problem, k: float, count: int = 10,
                       method: str = "automatic") -> ModesResult: ...
def solve_forced_response(problem: Problem, k: float, engine_order: int, omega_ratio: float,
                          amplitude: complex = 1.0, method: str = "automatic") -> ResponseResult: ...
def solve_response_sweep(problem: Problem, k: float, engine_order: int,
                         omega_ratios: Optional[Sequence[float]] = None,
                         amplitude: complex = 1.0, method: str = "automatic") -> SweepResult: ...

class StudyResult(Summary):
    # columns: level, sample, seed (uint64), quantity, R, k, value, blade, omega_ratio,
    # status, message (statistics/sample_record.hpp)
    records: dict
    threads: int
    flutter_tables_path: str

def run_study(tuned: BladeRow, geometry: CascadeGeometry, properties: Sequence[dict],
              levels: Sequence[float], samples: int, seed: int = 0,
              modes_k: Optional[float] = None,
              flutter_range: Optional[Tuple[float, float, int]] = None,
              response: Optional[Tuple[float, Sequence[int], Tuple[float, float, int]]] = None,
              threads: int = 1, correlation: Optional[FloatArray] = None,
              mach: float = 0.0) -> StudyResult: ...
def sample_seed(seed: int, sample: int) -> int: ...
def sample_row(tuned: BladeRow, properties: Sequence[dict], sigma: float,
               sample_seed: int) -> BladeRow: ...
