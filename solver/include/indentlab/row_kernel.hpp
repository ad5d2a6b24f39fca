#pragma once
/// @file row_kernel.hpp
/// The CPU versions of the interior row kernels (one per vector width, built
/// from the one row driver) and the choice of the one that runs. By default
/// the widest the CPU has; the environment variable INDENTLAB_ROW_KERNEL
/// (portable, avx2 or avx512) picks another, for testing the versions against
/// each other and for comparing speeds. Every version gives the same bits (the
/// solver is built without FMA contraction and each lane repeats the scalar
/// operations in their order).

#include <string>
#include <string_view>
#include <vector>

namespace indentlab {

/// A version of the interior row kernels, by its vector width.
enum class RowKernel {
  portable, ///< baseline x86-64 (SSE2, 16-byte vectors), or the build's own target elsewhere
  avx2,     ///< x86-64-v3 (AVX2, 32-byte vectors)
  avx512,   ///< x86-64-v4 (AVX-512, 64-byte vectors)
};

/// "portable", "avx2", "avx512".
std::string_view to_string(RowKernel k);

/// The versions this build has and this CPU can run, narrowest first
/// (always at least portable).
std::vector<RowKernel> supported_row_kernels();

/// The version INDENTLAB_ROW_KERNEL's value asks for, given the supported ones
/// (narrowest first): the widest supported one if value is empty, else the one
/// named. Throws InputError("INDENTLAB_ROW_KERNEL", ...) naming the value and
/// the supported versions if value names no version or one not supported.
RowKernel choose_row_kernel(std::string_view value, const std::vector<RowKernel>& supported);

/// The version in use: chosen once, on the first call, by
/// choose_row_kernel(getenv("INDENTLAB_ROW_KERNEL"), supported_row_kernels());
/// throws as choose_row_kernel does. A Simulation calls it when it is built,
/// so a bad value is refused there, before a step.
RowKernel row_kernel_in_use();

} // namespace indentlab
