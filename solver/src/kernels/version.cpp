// The choice of the interior rows' CPU version (indentlab/row_kernel.hpp):
// what the CPU supports, the environment override, and the version in use,
// which the rows' dispatch (kernels/plane_rows.cpp, kernels/axisym_rows.cpp)
// reads on every call.

#include "indentlab/row_kernel.hpp"

#include <atomic>
#include <cstdlib>
#include <string>

#include "indentlab/error.hpp"
#include "indentlab/testing/row_kernel_access.hpp"
#include "kernels/lanes.hpp"

namespace indentlab {

namespace {

constexpr const char* kVariable = "INDENTLAB_ROW_KERNEL";
constexpr RowKernel kAll[] = {RowKernel::portable, RowKernel::avx2, RowKernel::avx512};

// -1 until chosen, then the RowKernel's value.
std::atomic<int> in_use{-1};

std::string names(const std::vector<RowKernel>& ks) {
  std::string s;
  for (RowKernel k : ks)
    s += (s.empty() ? "" : ", ") + std::string(to_string(k));
  return s;
}

} // namespace

std::string_view to_string(RowKernel k) {
  switch (k) {
  case RowKernel::avx2: return "avx2";
  case RowKernel::avx512: return "avx512";
  default: return "portable";
  }
}

std::vector<RowKernel> supported_row_kernels() {
  std::vector<RowKernel> ks{RowKernel::portable};
#ifdef INDENTLAB_CPU_VERSIONS
  // The ISA levels the versions are built for (kernels/row_driver.hpp).
  if (__builtin_cpu_supports("x86-64-v3")) ks.push_back(RowKernel::avx2);
  if (__builtin_cpu_supports("x86-64-v4")) ks.push_back(RowKernel::avx512);
#endif
  return ks;
}

RowKernel choose_row_kernel(std::string_view value, const std::vector<RowKernel>& supported) {
  if (value.empty()) return supported.back();
  for (RowKernel k : kAll) {
    if (value != to_string(k)) continue;
    for (RowKernel s : supported)
      if (s == k) return k;
    throw InputError(kVariable, std::string(kVariable) + " = " + std::string(value) +
                                    ": this CPU (or build) does not run that version; it runs " +
                                    names(supported));
  }
  throw InputError(kVariable, std::string(kVariable) + " = " + one_line_text(value) +
                                  ": not a row-kernel version (portable, avx2 or avx512); this CPU runs " +
                                  names(supported));
}

RowKernel row_kernel_in_use() {
  int k = in_use.load(std::memory_order_relaxed);
  if (k < 0) {
    const char* value = std::getenv(kVariable);
    k = static_cast<int>(choose_row_kernel(value ? value : "", supported_row_kernels()));
    in_use.store(k, std::memory_order_relaxed);
  }
  return static_cast<RowKernel>(k);
}

void testing::use_row_kernel(RowKernel k) {
  in_use.store(static_cast<int>(choose_row_kernel(to_string(k), supported_row_kernels())),
               std::memory_order_relaxed);
}

} // namespace indentlab
