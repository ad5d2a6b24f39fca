/// @file analytic.cpp
/// The analytic references of analytic.hpp as the submodule analytic
/// (bindings.hpp), in the solver's dimensionless units.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "indentlab/analytic.hpp"

namespace indentlab::python {

void bind_analytic(py::module_& m) {
  namespace an = indentlab::analytic;
  py::module_ a = m.def_submodule("analytic", "Analytic references (docs/method.md section 4): c1 = 1, "
                                              "lengths in d, time in d/c1, stresses in lam + 2 mu.");
  a.def("rayleigh_speed", &an::rayleigh_speed, py::arg("kappa"), "Rayleigh wave speed cR/c1.");
  a.def("rayleigh_function", &an::rayleigh_function, py::arg("kappa"), py::arg("m"),
        "R(-m^2) of relation (19).");
  a.def("relation19_lhs", &an::relation19_lhs, py::arg("kappa"), py::arg("alpha"),
        "Left side of relation (19) at the edge speed alpha.");
  a.def("wedge_alpha", &an::wedge_alpha, py::arg("kappa"), py::arg("tan_theta"), py::arg("V"),
        "Contact-edge speed alpha/c1 of a smooth wedge pressed at V/c1, from relation (19); "
        "None above the limit V_R.");
  a.def("wedge_speed_limit", &an::wedge_speed_limit, py::arg("kappa"), py::arg("tan_theta"),
        "V_R: the largest indentation speed for which (19) has a root.");
  a.def("wedge_stress_amplitude", &an::wedge_stress_amplitude, py::arg("kappa"), py::arg("tan_theta"),
        "Amplitude A of the contact stress (18).");
  a.def("wedge_stress", &an::wedge_stress, py::arg("kappa"), py::arg("tan_theta"), py::arg("alpha"),
        py::arg("x"), py::arg("t"), "Contact stress (18) sigma_yy(x, 0, t).");
  a.def("wedge_alpha0", &an::wedge_alpha0, py::arg("tan_theta"), py::arg("V"),
        "Supersonic wedge: alpha0 = V / tan_theta.");
  a.def("parabola_J", &an::parabola_J, py::arg("kappa"), py::arg("k"), py::arg("alpha"),
        "The integral J_k(alpha) of relation (P).");
  a.def(
      "parabola_reference",
      [](double kappa, double b, double acceleration) -> py::object {
        const auto r = an::parabola_reference(kappa, b, acceleration);
        if (!r) return py::none();
        py::dict d;
        d["alpha"] = r->alpha;
        d["B"] = r->B;
        return d;
      },
      py::arg("kappa"), py::arg("b"), py::arg("a"),
      "Relation (P) for the uniformly accelerated parabola: {'alpha', 'B'}, or None.");
}

} // namespace indentlab::python
