/// @file io/run_writer_series.cpp
/// RunWriter's extra per-step series (run_writer.hpp, add_step_series): a
/// group of one-double-a-row datasets written at the rows of append_step.

#include "io/hdf5_write.hpp"
#include "io/run_writer_impl.hpp"

namespace indentlab {
using namespace h5;

void RunWriter::add_step_series(const std::string& group, const std::vector<std::string>& names) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("add_step_series");
  const std::string& pp = m.partial;
  if (!m.step_group.empty()) throw IoError("'" + pp + "': add_step_series called twice");
  if (group.empty() || group.find('/') != std::string::npos || names.empty())
    throw IoError("'" + pp + "': add_step_series: invalid group '" + group + "' or no series");
  for (const auto& n : names)
    if (n.empty() || n.find('/') != std::string::npos)
      throw IoError("'" + pp + "': add_step_series: invalid series name '" + n + "'");
  m.require_memory(m.headroom(2));
  m.reserve(16 * 1024);
  m.guarded([&] {
    Hid g = make_group(m.file.get(), group, pp, true);
    for (const auto& n : names)
      m.step_series.push_back(make_extendible(g.get(), n, ieee_f64(), {}, 1024, false, pp));
  });
  m.step_group = group;
  m.step_names = names;
}

void RunWriter::append_step_series(const std::vector<double>& values) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("append_step_series");
  if (m.step_group.empty()) throw IoError("'" + m.partial + "': append_step_series before add_step_series");
  if (values.size() != m.step_series.size())
    throw IoError("'" + m.partial + "': append_step_series: " + std::to_string(values.size()) +
                  " values, expected " + std::to_string(m.step_series.size()));
  m.reserve(8 * values.size() + 64);
  if (m.n_step_series % 1024 == 0) m.require_memory(m.headroom(2)); // a new chunk (append_step)
  m.guarded([&] {
    for (std::size_t k = 0; k < values.size(); ++k)
      append_row(m.step_series[k].get(), {}, m.n_step_series, native_double(), &values[k], m.partial,
                 m.step_group + "/" + m.step_names[k]);
  });
  ++m.n_step_series;
}

} // namespace indentlab
