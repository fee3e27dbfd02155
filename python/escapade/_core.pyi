"""
escapade's compiled library: noise-induced transitions in periodically forced nonlinear oscillators.

Every function taking a model accepts any of the model classes (one overload per model). Results are
dicts with the keys of the records the commands write; numeric arrays are numpy arrays, JSON null is
None (an undefined or unbounded number). defaults: the settings' defaults by kind, which the keywords
take; F_N: the frequency scale in Hz, f = Omega F_N.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
class Duffing:
    """
    x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + sigma xi(t)
    
    Parameters (keywords):
      eta: linear damping
      alpha: linear stiffness (negative: double well)
      beta: cubic stiffness (negative: softening)
      F: forcing amplitude
      Omega: forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
      gamma: quintic stiffness
      delta: nonlinear damping: the damping force is (eta + delta x^2) x'
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 2
    kind: typing.ClassVar[str] = 'duffing'
    parameters: typing.ClassVar[list] = ['eta', 'alpha', 'beta', 'F', 'Omega', 'gamma', 'delta']
    state_names: typing.ClassVar[list] = ['x', 'v']
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    @typing.overload
    def __init__(self, parameters: dict) -> None:
        """
        The model from a dict of its parameters (a record's 'model', its 'kind' included; how a pickle
        rebuilds it); the rest keep their defaults.
        """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        The model with the given parameters (keywords; the rest keep their defaults).
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> Duffing:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def F(self) -> float:
        """
        forcing amplitude
        """
    @F.setter
    def F(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Omega(self) -> float:
        """
        forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
        """
    @Omega.setter
    def Omega(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        linear stiffness (negative: double well)
        """
    @alpha.setter
    def alpha(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beta(self) -> float:
        """
        cubic stiffness (negative: softening)
        """
    @beta.setter
    def beta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta(self) -> float:
        """
        nonlinear damping: the damping force is (eta + delta x^2) x'
        """
    @delta.setter
    def delta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eta(self) -> float:
        """
        linear damping
        """
    @eta.setter
    def eta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        quintic stiffness
        """
    @gamma.setter
    def gamma(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
class DuffingOU:
    """
    x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + z, tau_c z' = -z + sigma xi(t)
    
    Parameters (keywords):
      eta: linear damping
      alpha: linear stiffness (negative: double well)
      beta: cubic stiffness (negative: softening)
      F: forcing amplitude
      Omega: forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
      gamma: quintic stiffness
      delta: nonlinear damping: the damping force is (eta + delta x^2) x'
      tau_c: correlation time of the OU noise force
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 3
    kind: typing.ClassVar[str] = 'duffing_ou'
    parameters: typing.ClassVar[list] = ['eta', 'alpha', 'beta', 'F', 'Omega', 'gamma', 'delta', 'tau_c']
    state_names: typing.ClassVar[list] = ['x', 'v', 'z']
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    @typing.overload
    def __init__(self, parameters: dict) -> None:
        """
        The model from a dict of its parameters (a record's 'model', its 'kind' included; how a pickle
        rebuilds it); the rest keep their defaults.
        """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        The model with the given parameters (keywords; the rest keep their defaults).
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> DuffingOU:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def F(self) -> float:
        """
        forcing amplitude
        """
    @F.setter
    def F(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Omega(self) -> float:
        """
        forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
        """
    @Omega.setter
    def Omega(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        linear stiffness (negative: double well)
        """
    @alpha.setter
    def alpha(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beta(self) -> float:
        """
        cubic stiffness (negative: softening)
        """
    @beta.setter
    def beta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta(self) -> float:
        """
        nonlinear damping: the damping force is (eta + delta x^2) x'
        """
    @delta.setter
    def delta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eta(self) -> float:
        """
        linear damping
        """
    @eta.setter
    def eta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        quintic stiffness
        """
    @gamma.setter
    def gamma(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
    @property
    def tau_c(self) -> float:
        """
        correlation time of the OU noise force
        """
    @tau_c.setter
    def tau_c(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DuffingBandpass:
    """
    x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + w, w = q', q'' + b q' + omega_c^2 q = b sigma xi(t)
    
    Parameters (keywords):
      eta: linear damping
      alpha: linear stiffness (negative: double well)
      beta: cubic stiffness (negative: softening)
      F: forcing amplitude
      Omega: forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
      gamma: quintic stiffness
      delta: nonlinear damping: the damping force is (eta + delta x^2) x'
      omega_c: centre frequency of the band-pass noise
      bandwidth: bandwidth b of the band-pass noise
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 4
    kind: typing.ClassVar[str] = 'duffing_bandpass'
    parameters: typing.ClassVar[list] = ['eta', 'alpha', 'beta', 'F', 'Omega', 'gamma', 'delta', 'omega_c', 'bandwidth']
    state_names: typing.ClassVar[list] = ['x', 'v', 'q', 'w']
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    @typing.overload
    def __init__(self, parameters: dict) -> None:
        """
        The model from a dict of its parameters (a record's 'model', its 'kind' included; how a pickle
        rebuilds it); the rest keep their defaults.
        """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        The model with the given parameters (keywords; the rest keep their defaults).
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> DuffingBandpass:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def F(self) -> float:
        """
        forcing amplitude
        """
    @F.setter
    def F(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Omega(self) -> float:
        """
        forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
        """
    @Omega.setter
    def Omega(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        linear stiffness (negative: double well)
        """
    @alpha.setter
    def alpha(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bandwidth(self) -> float:
        """
        bandwidth b of the band-pass noise
        """
    @bandwidth.setter
    def bandwidth(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beta(self) -> float:
        """
        cubic stiffness (negative: softening)
        """
    @beta.setter
    def beta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta(self) -> float:
        """
        nonlinear damping: the damping force is (eta + delta x^2) x'
        """
    @delta.setter
    def delta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eta(self) -> float:
        """
        linear damping
        """
    @eta.setter
    def eta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        quintic stiffness
        """
    @gamma.setter
    def gamma(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_c(self) -> float:
        """
        centre frequency of the band-pass noise
        """
    @omega_c.setter
    def omega_c(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
class Helmholtz:
    """
    x'' + eta x' + alpha x + kappa x^2 = F cos(Omega t) + sigma xi(t)
    
    Parameters (keywords):
      eta: linear damping
      alpha: linear stiffness
      kappa: quadratic stiffness (the well's asymmetry)
      F: forcing amplitude
      Omega: forcing frequency
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 2
    kind: typing.ClassVar[str] = 'helmholtz'
    parameters: typing.ClassVar[list] = ['eta', 'alpha', 'kappa', 'F', 'Omega']
    state_names: typing.ClassVar[list] = ['x', 'v']
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    @typing.overload
    def __init__(self, parameters: dict) -> None:
        """
        The model from a dict of its parameters (a record's 'model', its 'kind' included; how a pickle
        rebuilds it); the rest keep their defaults.
        """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        The model with the given parameters (keywords; the rest keep their defaults).
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> Helmholtz:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def F(self) -> float:
        """
        forcing amplitude
        """
    @F.setter
    def F(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Omega(self) -> float:
        """
        forcing frequency
        """
    @Omega.setter
    def Omega(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        linear stiffness
        """
    @alpha.setter
    def alpha(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eta(self) -> float:
        """
        linear damping
        """
    @eta.setter
    def eta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        quadratic stiffness (the well's asymmetry)
        """
    @kappa.setter
    def kappa(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
class DuffingArray2:
    """
    x_i'' + (eta + delta x_i^2) x_i' + (alpha + detune_i) x_i + beta x_i^3 + gamma x_i^5 + kappa sum_{j~i} (x_i - x_j) = F cos(Omega t) + sigma (sqrt(1 - common) xi_i + sqrt(common) xi_0), beams i = 1..N in a chain (ring = 1: a ring)
    
    Parameters (keywords):
      eta: linear damping
      alpha: linear stiffness (negative: double well)
      beta: cubic stiffness (negative: softening)
      F: forcing amplitude
      Omega: forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
      gamma: quintic stiffness
      delta: nonlinear damping: the damping force is (eta + delta x^2) x'
      kappa: coupling spring between neighbouring beams
      ring: 1: a ring (the last beam coupled to the first), 0: a chain
      common: share of each beam's noise variance common to all beams (0 .. 1)
      detune1: beam 1's stiffness mistuning
      detune2: beam 2's stiffness mistuning
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 4
    kind: typing.ClassVar[str] = 'duffing_array2'
    parameters: typing.ClassVar[list] = ['eta', 'alpha', 'beta', 'F', 'Omega', 'gamma', 'delta', 'kappa', 'ring', 'common', 'detune1', 'detune2']
    state_names: typing.ClassVar[list] = ['x1', 'x2', 'v1', 'v2']
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    @typing.overload
    def __init__(self, parameters: dict) -> None:
        """
        The model from a dict of its parameters (a record's 'model', its 'kind' included; how a pickle
        rebuilds it); the rest keep their defaults.
        """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        The model with the given parameters (keywords; the rest keep their defaults).
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> DuffingArray2:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def F(self) -> float:
        """
        forcing amplitude
        """
    @F.setter
    def F(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Omega(self) -> float:
        """
        forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
        """
    @Omega.setter
    def Omega(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        linear stiffness (negative: double well)
        """
    @alpha.setter
    def alpha(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beta(self) -> float:
        """
        cubic stiffness (negative: softening)
        """
    @beta.setter
    def beta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def common(self) -> float:
        """
        share of each beam's noise variance common to all beams (0 .. 1)
        """
    @common.setter
    def common(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta(self) -> float:
        """
        nonlinear damping: the damping force is (eta + delta x^2) x'
        """
    @delta.setter
    def delta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detune1(self) -> float:
        """
        beam 1's stiffness mistuning
        """
    @detune1.setter
    def detune1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detune2(self) -> float:
        """
        beam 2's stiffness mistuning
        """
    @detune2.setter
    def detune2(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eta(self) -> float:
        """
        linear damping
        """
    @eta.setter
    def eta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        quintic stiffness
        """
    @gamma.setter
    def gamma(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        coupling spring between neighbouring beams
        """
    @kappa.setter
    def kappa(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
    @property
    def ring(self) -> float:
        """
        1: a ring (the last beam coupled to the first), 0: a chain
        """
    @ring.setter
    def ring(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DuffingArray3:
    """
    x_i'' + (eta + delta x_i^2) x_i' + (alpha + detune_i) x_i + beta x_i^3 + gamma x_i^5 + kappa sum_{j~i} (x_i - x_j) = F cos(Omega t) + sigma (sqrt(1 - common) xi_i + sqrt(common) xi_0), beams i = 1..N in a chain (ring = 1: a ring)
    
    Parameters (keywords):
      eta: linear damping
      alpha: linear stiffness (negative: double well)
      beta: cubic stiffness (negative: softening)
      F: forcing amplitude
      Omega: forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
      gamma: quintic stiffness
      delta: nonlinear damping: the damping force is (eta + delta x^2) x'
      kappa: coupling spring between neighbouring beams
      ring: 1: a ring (the last beam coupled to the first), 0: a chain
      common: share of each beam's noise variance common to all beams (0 .. 1)
      detune1: beam 1's stiffness mistuning
      detune2: beam 2's stiffness mistuning
      detune3: beam 3's stiffness mistuning
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 6
    kind: typing.ClassVar[str] = 'duffing_array3'
    parameters: typing.ClassVar[list] = ['eta', 'alpha', 'beta', 'F', 'Omega', 'gamma', 'delta', 'kappa', 'ring', 'common', 'detune1', 'detune2', 'detune3']
    state_names: typing.ClassVar[list] = ['x1', 'x2', 'x3', 'v1', 'v2', 'v3']
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    @typing.overload
    def __init__(self, parameters: dict) -> None:
        """
        The model from a dict of its parameters (a record's 'model', its 'kind' included; how a pickle
        rebuilds it); the rest keep their defaults.
        """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        The model with the given parameters (keywords; the rest keep their defaults).
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> DuffingArray3:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def F(self) -> float:
        """
        forcing amplitude
        """
    @F.setter
    def F(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Omega(self) -> float:
        """
        forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)
        """
    @Omega.setter
    def Omega(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        linear stiffness (negative: double well)
        """
    @alpha.setter
    def alpha(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beta(self) -> float:
        """
        cubic stiffness (negative: softening)
        """
    @beta.setter
    def beta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def common(self) -> float:
        """
        share of each beam's noise variance common to all beams (0 .. 1)
        """
    @common.setter
    def common(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def delta(self) -> float:
        """
        nonlinear damping: the damping force is (eta + delta x^2) x'
        """
    @delta.setter
    def delta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detune1(self) -> float:
        """
        beam 1's stiffness mistuning
        """
    @detune1.setter
    def detune1(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detune2(self) -> float:
        """
        beam 2's stiffness mistuning
        """
    @detune2.setter
    def detune2(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detune3(self) -> float:
        """
        beam 3's stiffness mistuning
        """
    @detune3.setter
    def detune3(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def eta(self) -> float:
        """
        linear damping
        """
    @eta.setter
    def eta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        quintic stiffness
        """
    @gamma.setter
    def gamma(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        coupling spring between neighbouring beams
        """
    @kappa.setter
    def kappa(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
    @property
    def ring(self) -> float:
        """
        1: a ring (the last beam coupled to the first), 0: a chain
        """
    @ring.setter
    def ring(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Polynomial1:
    """
    A run-time polynomial model (1 coordinate(s), 0 auxiliary state(s)); build it with escapade.polynomial() or model_from_dict() from its dict:
    {'kind': 'polynomial', 'coordinates': [...], 'parameters': {...}, 'equations': {...}, ...}
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 2
    kind: typing.ClassVar[str] = 'polynomial'
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getattr__(self, arg0: str) -> float:
        ...
    def __init__(self, spec: dict) -> None:
        """
        The model from its dict (a record's 'model').
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> Polynomial1:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def Omega(self) -> float:
        """
        forcing frequency
        """
    @property
    def parameters(self) -> list[str]:
        """
        the parameters' names
        """
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
    @property
    def state_names(self) -> list[str]:
        """
        the state's components, in order
        """
class Polynomial2:
    """
    A run-time polynomial model (2 coordinate(s), 0 auxiliary state(s)); build it with escapade.polynomial() or model_from_dict() from its dict:
    {'kind': 'polynomial', 'coordinates': [...], 'parameters': {...}, 'equations': {...}, ...}
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 4
    kind: typing.ClassVar[str] = 'polynomial2'
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getattr__(self, arg0: str) -> float:
        ...
    def __init__(self, spec: dict) -> None:
        """
        The model from its dict (a record's 'model').
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> Polynomial2:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def Omega(self) -> float:
        """
        forcing frequency
        """
    @property
    def parameters(self) -> list[str]:
        """
        the parameters' names
        """
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
    @property
    def state_names(self) -> list[str]:
        """
        the state's components, in order
        """
class Polynomial1W:
    """
    A run-time polynomial model (1 coordinate(s), 1 auxiliary state(s)); build it with escapade.polynomial() or model_from_dict() from its dict:
    {'kind': 'polynomial', 'coordinates': [...], 'parameters': {...}, 'equations': {...}, ...}
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 3
    kind: typing.ClassVar[str] = 'polynomial1w'
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getattr__(self, arg0: str) -> float:
        ...
    def __init__(self, spec: dict) -> None:
        """
        The model from its dict (a record's 'model').
        """
    def __reduce__(self) -> tuple[type, tuple[typing.Any]]:
        ...
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> Polynomial1W:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def Omega(self) -> float:
        """
        forcing frequency
        """
    @property
    def parameters(self) -> list[str]:
        """
        the parameters' names
        """
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
    @property
    def state_names(self) -> list[str]:
        """
        the state's components, in order
        """
class PythonModel1:
    """
    A model from a Python function (1 coordinate(s)): its accelerations a(q, v, theta, parameters); build it with escapade.python_model()
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 2
    kind: typing.ClassVar[str] = 'python'
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getattr__(self, arg0: str) -> float:
        ...
    def __init__(self, record: dict, parameters: collections.abc.Sequence[str], values: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], help: collections.abc.Sequence[str], noise: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], guesses: collections.abc.Sequence[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]], response_range: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], address: typing.SupportsInt | typing.SupportsIndex, owner: typing.Any) -> None:
        """
        Built by escapade.python_model(), which checks and compiles the function.
        """
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> PythonModel1:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def Omega(self) -> float:
        """
        forcing frequency
        """
    @property
    def function_owner(self) -> typing.Any:
        """
        the Python object holding the function (escapade._python_model's)
        """
    @property
    def parameters(self) -> list[str]:
        """
        the parameters' names
        """
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
    @property
    def state_names(self) -> list[str]:
        """
        the state's components, in order
        """
class PythonModel2:
    """
    A model from a Python function (2 coordinate(s)): its accelerations a(q, v, theta, parameters); build it with escapade.python_model()
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    dim: typing.ClassVar[int] = 4
    kind: typing.ClassVar[str] = 'python2'
    def __eq__(self, other: typing.Any) -> typing.Any:
        ...
    def __getattr__(self, arg0: str) -> float:
        ...
    def __init__(self, record: dict, parameters: collections.abc.Sequence[str], values: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], help: collections.abc.Sequence[str], noise: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], guesses: collections.abc.Sequence[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]], response_range: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], address: typing.SupportsInt | typing.SupportsIndex, owner: typing.Any) -> None:
        """
        Built by escapade.python_model(), which checks and compiles the function.
        """
    def __repr__(self) -> str:
        ...
    def drift(self, t: typing.SupportsFloat | typing.SupportsIndex, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.float64]:
        """
        f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it
        (for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).
        """
    def replace(self, **kwargs) -> PythonModel2:
        """
        A copy with the given parameters changed.
        """
    def to_dict(self) -> typing.Any:
        """
        {'kind': ..., every parameter}
        """
    @property
    def Omega(self) -> float:
        """
        forcing frequency
        """
    @property
    def function_owner(self) -> typing.Any:
        """
        the Python object holding the function (escapade._python_model's)
        """
    @property
    def parameters(self) -> list[str]:
        """
        the parameters' names
        """
    @property
    def period(self) -> float:
        """
        forcing period 2 pi / Omega
        """
    @property
    def state_names(self) -> list[str]:
        """
        the state's components, in order
        """
@typing.overload
def attractors(model: Duffing, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: DuffingOU, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: DuffingBandpass, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: Helmholtz, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: DuffingArray2, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: DuffingArray3, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: Polynomial1, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: Polynomial2, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: Polynomial1W, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: PythonModel1, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
@typing.overload
def attractors(model: PythonModel2, *, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> typing.Any:
    """
    The escape problem: every orbit at Omega by name, the start attractor, the destinations and their
    capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,
    escape_criterion}; ValueError when start or a destination names no stable orbit.
    """
def barrier_fit(sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], rate: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, rate_low: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] | None = None, rate_high: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] | None = None, events: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] | None = None, confidence: typing.SupportsFloat | typing.SupportsIndex = 0.95) -> typing.Any:
    """
    The barrier U from escape rates: the weighted least-squares line log lambda = log C - U / sigma^2
    (the quasipotential command's 'monte_carlo_fit'). Weights from the events behind each rate (se of
    log lambda = 1 / sqrt(events)) or from the rates' confidence intervals. Returns U with its interval
    (lower, upper), log C, chi^2 and the sigma window (the slope depends on it): {barrier, lower, upper,
    standard_error, confidence, log_prefactor, chi_square, dof, sigma_window, fit}.
    """
@typing.overload
def basins(model: Duffing, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: DuffingOU, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: DuffingBandpass, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: Helmholtz, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: DuffingArray2, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: DuffingArray3, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: Polynomial1, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: Polynomial2, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: Polynomial1W, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: PythonModel1, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def basins(model: PythonModel2, *, nx: typing.SupportsInt | typing.SupportsIndex = 401, nv: typing.SupportsInt | typing.SupportsIndex = 401, x_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, x_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, v_min: typing.SupportsFloat | typing.SupportsIndex = -1.5, v_max: typing.SupportsFloat | typing.SupportsIndex = 1.5, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_periods: typing.SupportsInt | typing.SupportsIndex = 3000, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, threads: typing.SupportsInt | typing.SupportsIndex = 0, x_axis: str = '', v_axis: str = '', through: str = '', at: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex] = {}, progress: typing.Any = None) -> dict:
    """
    Basins of attraction on the section at `phase`: the basins command's JSON {version, model, settings,
    axes, attractors, period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds}
    with labels (nv x nx uint8, labels[i, j] for (x[j], v[i]): one label per stable orbit (see
    'legend'), then diverged, then undetermined), x and v as numpy arrays. Releases the GIL;
    progress(done, total) counts decided grid points; Ctrl-C stops the run. The slice: x_axis and
    v_axis name its coordinates (default q_0, q_0'), through names the orbit whose section point
    it passes through (default: none, others 0; several beams: the first stable orbit), at sets
    single coordinates {name: value}.
    """
@typing.overload
def continuation(model: Duffing, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: DuffingOU, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: DuffingBandpass, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: Helmholtz, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: DuffingArray2, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: DuffingArray3, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: Polynomial1, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: Polynomial2, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: Polynomial1W, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: PythonModel1, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continuation(model: PythonModel2, parameter: str, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex, *, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024, start: str = '', follow_branches: bool = True) -> dict:
    """
    The period-1 orbits continued in any continuable parameter (F, beta, kappa, ...) over [lower, upper],
    as frequency_response gives them for Omega, from the orbit named `start` in the landscape at
    `lower` ("": the lowest); special points under folds, period_doublings and branch_points; with
    follow_branches, the branches leaving each branch point (both ways) under 'branches' {name,
    branch_point, direction, points, complete, covered}, their points in 'curve' after the curve's.
    """
@typing.overload
def continued_orbits(model: Duffing) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: DuffingOU) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: DuffingBandpass) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: Helmholtz) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: DuffingArray2) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: DuffingArray3) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: Polynomial1) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: Polynomial2) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: Polynomial1W) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: PythonModel1) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
@typing.overload
def continued_orbits(model: PythonModel2) -> list:
    """
    Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).
    """
def escape_statistics(outcome: collections.abc.Sequence[str], periods: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], *, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, slowest_multiplier: typing.SupportsFloat | typing.SupportsIndex = 0.0, horizon: typing.SupportsInt | typing.SupportsIndex = 0, confidence: typing.SupportsFloat | typing.SupportsIndex = 0.95, bin_size: typing.SupportsInt | typing.SupportsIndex = 50, draws: typing.SupportsInt | typing.SupportsIndex = 10, seed: typing.SupportsInt | typing.SupportsIndex = 0) -> typing.Any:
    """
    escape_mc's statistics of trials given as outcomes ('escaped', 'censored', 'diverged') and periods:
    counts, median and quartiles (Brookmeyer-Crowley intervals), the escape rate from the exponential
    tail after tail_start (< 0: three relaxation times of slowest_multiplier; Poisson interval), the
    Kaplan-Meier survival and the paper's resampled P_H(t) over [0, horizon] (0: the longest trial).
    """
def fit_analytic(omega: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], amplitude: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], sign: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> typing.Any:
    """
    Step 1: the paper's analytic fit (Nayfeh's curve, eta = F0) with NLopt: {step, algorithm, values,
    std_errors, cost, rms, evaluations, stop_reason, model, identified, not_identified, identification,
    condition_number, residual_at_precision[, note]} (a null standard error is a parameter not
    identified).
    """
def fit_numerical(omega: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], amplitude: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], sign: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], start: Duffing) -> typing.Any:
    """
    Step 2: (beta, F, eta) refined against the continued response with NLopt BOBYQA, from the analytic
    step in units of the largest amplitude, from `start` and from scaled variants, keeping the best: as
    fit_analytic, with starts [{start, rms}] and best_start.
    """
@typing.overload
def frequency_response(model: Duffing, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: DuffingOU, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: DuffingBandpass, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: Helmholtz, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: DuffingArray2, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: DuffingArray3, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: Polynomial1, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: Polynomial2, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: Polynomial1W, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: PythonModel1, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
@typing.overload
def frequency_response(model: PythonModel2, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.75, omega_max: typing.SupportsFloat | typing.SupportsIndex = 1.05, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.02, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 1024) -> dict:
    """
    The period-1 frequency response by pseudo-arclength continuation in Omega: frequency_response's JSON
    {version, model, method, settings, points, complete, period_map_evaluations, folds, period_doublings[,
    bistable_range]} and its CSV's columns under 'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x,
    mu<k>_re, mu<k>_im, stability, floquet_type, branch}.
    """
def harmonic_balance_curve(model: Duffing, *, points: typing.SupportsInt | typing.SupportsIndex = 2000) -> typing.Any:
    """
    Single-term harmonic balance keeping the full alpha - Omega^2 term (the cubic oscillator): {amplitude,
    Omega, sign}.
    """
def harmonic_balance_folds(model: Duffing, *, omega_min: typing.SupportsFloat | typing.SupportsIndex = 0.3, omega_max: typing.SupportsFloat | typing.SupportsIndex = 2.0) -> typing.Any:
    """
    The folds of the harmonic-balance curve: {Omega, amplitude}.
    """
@typing.overload
def landscape(model: Duffing, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: DuffingOU, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: DuffingBandpass, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: Helmholtz, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: DuffingArray2, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: DuffingArray3, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: Polynomial1, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: Polynomial2, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: Polynomial1W, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: PythonModel1, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
@typing.overload
def landscape(model: PythonModel2, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    The model's landscape at model.Omega, the one escape problems, basins and the commands use: every
    period-1 orbit the continuation in Omega crosses there and shooting from the model's guesses finds,
    stable or not, each as
    periodic_orbits gives it with its 'name' (the paper's high, low and saddle; an array's HL: beam 1 high,
    beam 2 low), 'unstable_dimension', 'index' (sign det(I - M)) and 'amplitudes' per displacement;
    'stable' (their names), 'index_sum' and 'complete' (the indices sum to 1 when no orbit is missing)
    with 'completeness', the check in words.
    """
def model_from_dict(record: dict) -> typing.Any:
    """
    The model of a record: a dict of its parameters with its 'kind', or any output holding one under
    'model' or 'settings.model'.
    """
def nayfeh_curve(beta: typing.SupportsFloat | typing.SupportsIndex, F0: typing.SupportsFloat | typing.SupportsIndex, eta: typing.SupportsFloat | typing.SupportsIndex, *, points: typing.SupportsInt | typing.SupportsIndex = 2000) -> typing.Any:
    """
    Nayfeh's first-order curve Omega = 1 + 3/8 beta A^2 +- sqrt(F0^2/(4A^2) - eta^2/4): {amplitude,
    Omega, sign} (the root's sign, +1 or -1). PAPER_ANALYTIC_FIT holds the paper's (beta, F0, eta).
    """
def nayfeh_folds(beta: typing.SupportsFloat | typing.SupportsIndex, F0: typing.SupportsFloat | typing.SupportsIndex, eta: typing.SupportsFloat | typing.SupportsIndex) -> typing.Any:
    """
    The folds of Nayfeh's curve: {Omega, amplitude}.
    """
def normals(seed: typing.SupportsInt | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, steps_per_period: typing.SupportsInt | typing.SupportsIndex, first_step: typing.SupportsInt | typing.SupportsIndex, count: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    The standard normals that trial `trial` draws at its draws first_step .. first_step+count-1, on a grid
    of steps_per_period draws per forcing period (steps times the scheme's normals per step).
    """
@typing.overload
def periodic_orbits(model: Duffing, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: DuffingOU, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: DuffingBandpass, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: Helmholtz, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: DuffingArray2, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: DuffingArray3, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: Polynomial1, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: Polynomial2, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: Polynomial1W, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: PythonModel1, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def periodic_orbits(model: PythonModel2, *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> list:
    """
    All period-1 orbits found by shooting from the model's guesses, sorted by amplitude. An orbit:
    {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real, imaginary),
    first_harmonic_amplitude, max_abs_x, residual}.
    """
@typing.overload
def quasipotential(model: Duffing, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: DuffingOU, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: DuffingBandpass, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: Helmholtz, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: DuffingArray2, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: DuffingArray3, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: Polynomial1, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: Polynomial2, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: Polynomial1W, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: PythonModel1, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential(model: PythonModel2, direction: str = 'high_to_low', *, method: str = 'both', steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, launch_level: typing.SupportsFloat | typing.SupportsIndex = 1e-08, grid: typing.SupportsInt | typing.SupportsIndex = 256, prefactor: bool = True, sigma: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], progress: typing.Any = None) -> dict:
    """
    The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle
    orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,
    rate ~ C exp(-U / sigma^2): the quasipotential command's record of one direction {direction, Omega,
    barrier, start, destination, saddle, shooting, direct, relative_difference}, its settings, and the
    paths {shooting, direct} (each {t, x, v, u, action}). method 'shooting' is the action plot, 'direct' the minimisation
    of the x-only action over a growing horizon, 'both' runs both and 'barrier' is the lower.
    With the action plot, 'prefactor' holds the rate from theory, lambda = C exp(-U / sigma^2) per period
    ({C, fluctuation, multiplier, exponent, closest, spread, cycling, launch_angle, launch_phase, seconds}),
    and 'predicted' the rate at each `sigma` [{sigma, rate_per_period, difficulty, asymptotic}]; where C could
    not be computed, 'prefactor_failure' says why.
    ValueError when the model is not bistable there or not two-dimensional.
    """
@typing.overload
def quasipotential_curve(model: Duffing, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: DuffingOU, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: DuffingBandpass, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: Helmholtz, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: DuffingArray2, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: DuffingArray3, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: Polynomial1, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: Polynomial2, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: Polynomial1W, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: PythonModel1, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def quasipotential_curve(model: PythonModel2, *, count: typing.SupportsInt | typing.SupportsIndex = 20, method: str = 'direct', progress: typing.Any = None) -> typing.Any:
    """
    Both barriers at `count` frequencies inside the bistable range (between the continuation's jump-down
    and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust one) or
    'shooting': {Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}. progress(done,
    count) counts finished frequencies; Ctrl-C stops the run.
    """
@typing.overload
def rare_event_rate(model: Duffing, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: DuffingOU, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: DuffingBandpass, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: Helmholtz, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: DuffingArray2, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: DuffingArray3, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: Polynomial1, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: Polynomial2, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: Polynomial1W, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: PythonModel1, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
@typing.overload
def rare_event_rate(model: PythonModel2, sigma: typing.SupportsFloat | typing.SupportsIndex, *, score: str = 'distance', replicas: typing.SupportsInt | typing.SupportsIndex = 200, kill: typing.SupportsInt | typing.SupportsIndex = 10, runs: typing.SupportsInt | typing.SupportsIndex = 10, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], start_level: typing.SupportsFloat | typing.SupportsIndex = 1.0, burn_in: typing.SupportsInt | typing.SupportsIndex = -1, first_run: typing.SupportsInt | typing.SupportsIndex = 0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 10000000, max_periods: typing.SupportsInt | typing.SupportsIndex = 10000000, capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, progress: typing.Any = None) -> dict:
    """
    Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,
    total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.
    
    Keys: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,
    kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,
    covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,
    confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,
    runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),
    interrupted, wall_seconds.
    """
def read_sweep(path: str, *, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, a_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, frequency_column: str = '', frequency_unit: str = '', amplitude_column: str = '', amplitude_unit: str = '', branch_column: str = '', direction_column: str = '', order_column: str = '') -> typing.Any:
    """
    A sweep CSV as arrays: {omega, amplitude (divided by a_p), sign (the branch: +1 high, -1 low), a_p,
    f_n, branches_from_direction, frequency_column, frequency_unit, amplitude_column, amplitude_unit,
    amplitude_scale}. The columns' names (empty: f_hz | omega, amplitude, branch, direction, order) and
    the frequency's unit (hz, omega or rad/s; empty: from the column's name) as sysid's --*-column and
    --frequency-unit.
    """
@typing.overload
def replay_trial(model: Duffing, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: DuffingOU, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: DuffingBandpass, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: Helmholtz, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: DuffingArray2, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: DuffingArray3, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: Polynomial1, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: Polynomial2, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: Polynomial1W, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: PythonModel1, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def replay_trial(model: PythonModel2, sigma: typing.SupportsFloat | typing.SupportsIndex, trial: typing.SupportsInt | typing.SupportsIndex, *, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> dict:
    """
    One trial alone, bit for bit as in run_ensemble, with its section point after every period:
    {trial, outcome, periods, section_points (periods x dim), state_names}.
    """
@typing.overload
def run_ensemble(model: Duffing, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: DuffingOU, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: DuffingBandpass, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: Helmholtz, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: DuffingArray2, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: DuffingArray3, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: Polynomial1, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: Polynomial2, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: Polynomial1W, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: PythonModel1, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def run_ensemble(model: PythonModel2, sigma: typing.SupportsFloat | typing.SupportsIndex, *, trials: typing.SupportsInt | typing.SupportsIndex = 200, periods: typing.SupportsInt | typing.SupportsIndex = 5000, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 128, scheme: str = 'ou-strang', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, start: str = 'high', to: collections.abc.Sequence[str] = [], capture_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 10.0, first_trial: typing.SupportsInt | typing.SupportsIndex = 0, tail_start: typing.SupportsFloat | typing.SupportsIndex = -1.0, progress: typing.Any = None) -> dict:
    """
    Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the
    GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and
    raises KeyboardInterrupt carrying the partial result as its .result.
    
    Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,
    periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors
    {<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, destinations [{name, capture_center, capture_radius,
    capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,
    lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate
    {rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},
    survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,
    std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,
    escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials
    {trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name
    attractors of the landscape (to: default every other stable orbit).
    """
@typing.overload
def shoot(model: Duffing, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: DuffingOU, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: DuffingBandpass, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: Helmholtz, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: DuffingArray2, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: DuffingArray3, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: Polynomial1, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: Polynomial2, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: Polynomial1W, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: PythonModel1, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
@typing.overload
def shoot(model: PythonModel2, guess: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, steps_per_period: typing.SupportsInt | typing.SupportsIndex = 2048) -> typing.Any:
    """
    Newton on the period map from a section point: the orbit (as periodic_orbits gives them), or None if
    it does not converge.
    """
def simulate_sweep(model: Duffing, *, f_high_hz: typing.SupportsFloat | typing.SupportsIndex = 20.0, f_low_hz: typing.SupportsFloat | typing.SupportsIndex = 15.0, frequencies: typing.SupportsInt | typing.SupportsIndex = 51, f_n: typing.SupportsFloat | typing.SupportsIndex = 20.0, sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, measurement_noise: typing.SupportsFloat | typing.SupportsIndex = 0.0, seed: typing.SupportsInt | typing.SupportsIndex = 1, csv_path: str = '') -> dict:
    """
    A quasi-static sweep down then up (the experiment's protocol): {f_hz, omega, amplitude, direction,
    branch}; with csv_path, also written in sysid's input format.
    """
def trial_protocol(model: Duffing, *, sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0045, seed: typing.SupportsInt | typing.SupportsIndex = 1, trial: typing.SupportsInt | typing.SupportsIndex = 0, dt: typing.SupportsFloat | typing.SupportsIndex = 0.001) -> dict:
    """
    The experiment's trial: ramp 20 -> 18 Hz over 40 s, hold, noise on at 70 s, end at 225 s (seconds via
    f_n); the time series and the escape seen from the amplitude envelope: {t_s, x, f_hz, sigma,
    envelope_t_s, envelope, escape_time_s, escape_periods_after_noise, high_amplitude, low_amplitude,
    threshold}.
    """
F_N: float = 20.0
PAPER_ANALYTIC_FIT: dict = {'beta': -0.48, 'F0': 0.0104, 'eta': 0.0104}
__version__: str
defaults: dict = {'shooting': {'steps_per_period': 2048, 'max_iterations': 40, 'tolerance': 1e-12}, 'continuation': {'parameter': 'Omega', 'lower': 0.75, 'upper': 1.05, 'initial_step': 0.005, 'min_step': 1e-07, 'max_step': 0.02, 'max_points': 20000, 'steps_per_period': 1024, 'tolerance': 1e-11, 'special_tolerance': 1e-10, 'f_n': 20.0, 'follow_branches': True}, 'ensemble': {'sigma': 0.0045, 'steps_per_period': 128, 'dt': 0.0, 'scheme': 'ou-strang', 'periods': 5000, 'trials': 200, 'first_trial': 0, 'seed': 1, 'threads': 0}, 'escape': {'start': 'high', 'to': list(), 'capture_radius': 0.0, 'divergence_bound': 10.0}, 'statistics': {'horizon': 0, 'tail_start': -1.0, 'slowest_multiplier': 0.0, 'confidence': 0.95, 'bin_size': 50, 'draws': 10, 'seed': 0}, 'basins': {'x_min': -1.5, 'x_max': 1.5, 'v_min': -1.5, 'v_max': 1.5, 'nx': 401, 'nv': 401, 'phase': 0.0, 'max_periods': 3000, 'steps_per_period': 128, 'divergence_bound': 10.0, 'threads': 0, 'x_axis': '', 'v_axis': '', 'through': ''}, 'read_sweep': {'f_n': 20.0, 'a_p': 0.0, 'minimum_samples': 3, 'frequency_column': '', 'frequency_unit': '', 'amplitude_column': '', 'amplitude_unit': '', 'branch_column': '', 'direction_column': '', 'order_column': ''}, 'sweep': {'f_high_hz': 20.0, 'f_low_hz': 15.0, 'frequencies': 51, 'f_n': 20.0, 'settle_periods': 600, 'ramp_periods': 100, 'measure_periods': 20, 'steps_per_period': 256, 'sigma': 0.0, 'measurement_noise': 0.0, 'seed': 1}, 'protocol': {'f_start_hz': 20.0, 'f_hold_hz': 18.0, 'ramp_end_s': 40.0, 'noise_on_s': 70.0, 'end_s': 225.0, 'f_n': 20.0, 'sigma': 0.0045, 'dt': 0.001, 'samples_per_second': 200, 'seed': 1, 'trial': 0, 'escape_hold_periods': 20}, 'quasipotential': {'method': 'both', 'steps_per_period': 128, 'launch_level': 1e-08, 'grid': 256, 'prefactor': True, 'prefactor_steps_per_period': 256, 'angles': 24, 'phases': 8, 'phase_range': 3.141592653589793, 'refine_seeds': 4, 'coarse_grid': 64, 'initial_periods': 40}, 'rare_event': {'sigma': 0.003, 'steps_per_period': 128, 'dt': 0.0, 'scheme': 'ou-strang', 'score': 'distance', 'start_level': 1.0, 'burn_in': -1, 'replicas': 200, 'kill': 10, 'runs': 10, 'seed': 1, 'first_run': 0, 'max_iterations': 10000000, 'max_periods': 10000000, 'threads': 0}}
