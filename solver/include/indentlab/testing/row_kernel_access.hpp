#pragma once
/// @file row_kernel_access.hpp
/// Test-only switch of the row-kernel version in use (indentlab/row_kernel.hpp),
/// for the tests that run every version in one process; programs choose it
/// through INDENTLAB_ROW_KERNEL. Not thread safe against running simulations:
/// switch between runs.

#include "indentlab/row_kernel.hpp"

namespace indentlab::testing {

/// Make k the version in use from now on; throws InputError if this CPU or
/// build does not support it.
void use_row_kernel(RowKernel k);

} // namespace indentlab::testing
