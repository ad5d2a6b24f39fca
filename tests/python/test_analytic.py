"""indentlab.analytic against the reference table tests/data/alpha_rt.csv
(relation (19) and the Rayleigh speed tabulated independently; the C++
test_analytic reads the same table with the same tolerances) and the
Rayleigh equation itself."""
import csv
import math

import pytest

from conftest import ROOT
from indentlab import analytic


def rows():
    with open(ROOT / "tests" / "data" / "alpha_rt.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("row", rows(), ids=lambda r: f"kappa{r['kappa']}-V{r['V_over_c1']}")
def test_alpha_rt_table(row):
    kappa, tan_theta, V = float(row["kappa"]), float(row["tan_theta"]), float(row["V_over_c1"])
    assert analytic.rayleigh_speed(kappa) == pytest.approx(float(row["cR_over_c1"]), abs=2e-6)
    alpha = analytic.wedge_alpha(kappa, tan_theta, V)
    if row["regime"] == "subsonic":
        assert alpha == pytest.approx(float(row["alpha_over_c1"]), abs=2e-6)
        assert V < analytic.wedge_speed_limit(kappa, tan_theta)
    else:
        assert alpha is None
    if row["regime"] == "supersonic":
        assert analytic.wedge_alpha0(tan_theta, V) == pytest.approx(float(row["alpha_over_c1"]), abs=2e-6)


@pytest.mark.parametrize("kappa", [0.1, 0.25, 0.3, 0.5])
def test_rayleigh_speed_solves_the_rayleigh_equation(kappa):
    s = analytic.rayleigh_speed(kappa)
    c2 = math.sqrt(kappa)
    residual = (2 - s * s / kappa) ** 2 - 4 * math.sqrt(1 - s * s) * math.sqrt(1 - s * s / kappa)
    assert 0 < s < c2 and abs(residual) < 1e-9


def test_parabola_reference_is_the_root_of_relation_P():
    kappa, b, a = 0.3, 0.4, 0.08
    ref = analytic.parabola_reference(kappa, b, a)
    assert set(ref) == {"alpha", "B"} and 0 < ref["alpha"] < analytic.rayleigh_speed(kappa)
    # (P): a / (2 b) = J0(alpha) / J2(alpha), B = 2 alpha kappa^2 b / J2.
    J0, J2 = (analytic.parabola_J(kappa, k, ref["alpha"]) for k in (0, 2))
    assert J0 / J2 == pytest.approx(a / (2 * b), rel=1e-9)
    assert ref["B"] == pytest.approx(2 * ref["alpha"] * kappa ** 2 * b / J2, rel=1e-12)
