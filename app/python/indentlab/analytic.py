"""The analytic references of docs/method.md section 4, from the solver
library (indentlab/analytic.hpp), in its units: c1 = 1, lengths in d, time
in d/c1, stresses in lam + 2 mu; kappa = (c2/c1)^2 in (0, 1/2].

    from indentlab import analytic
    alpha = analytic.wedge_alpha(0.3, 0.1, 0.0273861)   # relation (19): 0.18839
"""
from ._core import analytic as _solver

__all__ = ["parabola_J", "parabola_reference", "rayleigh_function", "rayleigh_speed", "relation19_lhs",
           "wedge_alpha", "wedge_alpha0", "wedge_speed_limit", "wedge_stress", "wedge_stress_amplitude"]

parabola_J = _solver.parabola_J
parabola_reference = _solver.parabola_reference
rayleigh_function = _solver.rayleigh_function
rayleigh_speed = _solver.rayleigh_speed
relation19_lhs = _solver.relation19_lhs
wedge_alpha = _solver.wedge_alpha
wedge_alpha0 = _solver.wedge_alpha0
wedge_speed_limit = _solver.wedge_speed_limit
wedge_stress = _solver.wedge_stress
wedge_stress_amplitude = _solver.wedge_stress_amplitude
