// The plane interior row: the row driver instantiated for the plane stencil,
// per precision and CPU vector width.

#include "kernels/rows.hpp"

#include "geometry/plane_stencil.hpp"
#include "kernels/row_driver.hpp"

namespace indentlab::kernels {

namespace {
using RowStencil = plane::Stencil;
INDENTLAB_FOR_EACH_CPU(INDENTLAB_DEFINE_ROW_VERSION)
} // namespace

// The dispatch to the version in use (kernels/row_driver.hpp).
void interior_row(const double* pu, const double* pv, double* qu, double* qv, const double* keep,
                  const double* scale, const plane::Stencil::Coefficients<double>& c, int i0, int i1,
                  std::ptrdiff_t S) {
  INDENTLAB_CALL_CPU_VERSION(row_version, pu, pv, qu, qv, keep, scale, c, i0, i1, S);
}
void interior_row(const float* pu, const float* pv, float* qu, float* qv, const float* keep,
                  const float* scale, const plane::Stencil::Coefficients<float>& c, int i0, int i1,
                  std::ptrdiff_t S) {
  INDENTLAB_CALL_CPU_VERSION(row_version, pu, pv, qu, qv, keep, scale, c, i0, i1, S);
}

} // namespace indentlab::kernels
