#pragma once
// Internal: the colour maps of the field view. Both are made for a dark
// background (projectors): the diverging map is dark in the middle (zero is
// close to the background, so the undisturbed solid stays calm and the waves
// stand out), the sequential one starts dark.

#include <vtkSmartPointer.h>

class vtkLookupTable;

namespace indentlab::ui::detail {

/// Blue - near-black - orange, symmetric; for signed fields, centred on zero.
vtkSmartPointer<vtkLookupTable> diverging_lookup_table();
/// Black - purple - orange - pale yellow (inferno-like); for magnitudes.
vtkSmartPointer<vtkLookupTable> sequential_lookup_table();

} // namespace indentlab::ui::detail
