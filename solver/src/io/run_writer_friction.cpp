/// @file io/run_writer_friction.cpp
/// The /friction group of a friction run's file (run_writer.hpp,
/// docs/friction.md): the stick zone's edge and the surface shear and
/// state, one row per stored step. Only friction runs have it.

#include "io/hdf5_write.hpp"
#include "io/run_writer_impl.hpp"

namespace indentlab {

using namespace h5;

namespace {
constexpr const char* friction_row_names[2] = {"sigma_xy", "state"};
} // namespace

void RunWriter::add_friction() {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("add_friction");
  const std::string& pp = m.partial;
  if (m.friction_edge.valid()) throw IoError("'" + pp + "': add_friction called twice");
  m.require_memory(m.headroom(2));
  m.reserve(16 * 1024);
  m.guarded([&] {
    Hid g = make_group(m.file.get(), "friction", pp, true);
    const hsize_t rows = layout::surface_chunk_rows(m.nx);
    for (int i = 0; i < 2; ++i)
      m.friction_rows[i] =
          make_extendible(g.get(), friction_row_names[i], ieee_f64(), {m.nx}, rows, false, pp);
    m.friction_edge = make_extendible(g.get(), "stick_edge", ieee_f64(), {}, 1024, false, pp);
  });
}

void RunWriter::append_friction(double stick_edge, const std::vector<double>& sigma_xy,
                                const std::vector<double>& state) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("append_friction");
  if (!m.friction_edge.valid()) throw IoError("'" + m.partial + "': append_friction before add_friction");
  const std::vector<double>* rows[2] = {&sigma_xy, &state};
  for (int i = 0; i < 2; ++i)
    if (rows[i]->size() != m.nx)
      throw IoError("'" + m.partial + "': append_friction: " + friction_row_names[i] + " has " +
                    std::to_string(rows[i]->size()) + " values, expected nx = " + std::to_string(m.nx));
  const hsize_t surface_rows = layout::surface_chunk_rows(m.nx);
  m.reserve((m.n_friction % surface_rows == 0 ? 2 * 8 * surface_rows * m.nx : 0) +
            (m.n_friction % 1024 == 0 ? 8 * 1024 : 0) + 64);
  if (m.n_friction % surface_rows == 0 || m.n_friction % 1024 == 0) m.require_memory(m.headroom(2));
  m.guarded([&] {
    for (int i = 0; i < 2; ++i)
      append_row(m.friction_rows[i].get(), {m.nx}, m.n_friction, native_double(), rows[i]->data(), m.partial,
                 std::string("friction/") + friction_row_names[i]);
    append_row(m.friction_edge.get(), {}, m.n_friction, native_double(), &stick_edge, m.partial,
               "friction/stick_edge");
  });
  ++m.n_friction;
}

} // namespace indentlab
