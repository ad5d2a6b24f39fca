// The engine of the axisymmetric (r-z) geometry, in double and float: every part of a
// step (step/engine.hpp lists the files) instantiated here.

#include "closure/paper.hpp"
#include "closure/sbp_surface.hpp"
#include "contact/block_contact.hpp"
#include "contact/friction_node.hpp"
#include "contact/nodal.hpp"
#include "damping/layer.hpp"
#include "energy/block_budget.hpp"
#include "energy/budget.hpp"
#include "fields/field_sweep.hpp"
#include "fields/node_value.hpp"
#include "geometry/rows.hpp"
#include "step/advance.hpp"
#include "step/blocked.hpp"
#include "step/divergence_check.hpp"
#include "step/engine_setup.hpp"
#include "step/state_access.hpp"

namespace indentlab {

template class Engine<double, AxisymGeometry>;
template class Engine<float, AxisymGeometry>;

} // namespace indentlab
