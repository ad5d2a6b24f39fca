#pragma once
/// @file row_lanes.hpp
/// Explicit vectors for the row kernels of both geometries (simulation.cpp,
/// geometry_axisym.cpp): W lanes of Real as a GCC/Clang vector extension,
/// unaligned loads and stores through memcpy. Internal header.

#include <cstring>

namespace indentlab::lanes {

template <typename Real, int W> struct Lanes {
  typedef Real type __attribute__((vector_size(W * sizeof(Real))));
};
template <typename V, typename Real> [[gnu::always_inline]] inline void load(V& v, const Real* p) {
  std::memcpy(&v, p, sizeof v);
}
template <typename V, typename Real> [[gnu::always_inline]] inline void store(Real* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}

} // namespace indentlab::lanes
