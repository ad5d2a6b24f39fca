/// @file table_h5.cpp
/// The HDF5 copy of a sweep's results table, results.h5 (sweep.hpp).

#include <algorithm>
#include <cmath>
#include <limits>

#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/h5_image.hpp"
#include "indentlab/sweep.hpp"

// HDF5 C macros expand to C casts; confine them to small wrappers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <hdf5.h>
namespace {
hid_t h5p_default() {
  return H5P_DEFAULT;
}
hid_t h5s_all() {
  return H5S_ALL;
}
hid_t h5t_double() {
  return H5T_NATIVE_DOUBLE;
}
hid_t h5t_int64() {
  return H5T_NATIVE_INT64;
}
hid_t h5t_c_s1() {
  return H5T_C_S1;
}
size_t h5t_variable() {
  return H5T_VARIABLE;
}
} // namespace
#pragma GCC diagnostic pop

namespace indentlab {

namespace {

/// RAII for an hid_t with its close function.
struct H5Handle {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  H5Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~H5Handle() {
    if (id >= 0 && close) close(id);
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
};

void check(bool ok, const std::string& path, const std::string& what) {
  if (!ok) throw IoError("cannot write '" + path + "': HDF5 " + what + " failed");
}

void write_string_attribute(hid_t obj, const char* name, const std::string& value, const std::string& path) {
  H5Handle type(H5Tcopy(h5t_c_s1()), H5Tclose);
  check(type.id >= 0 && H5Tset_size(type.id, std::max<std::size_t>(1, value.size())) >= 0, path,
        "string type");
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle attr(H5Acreate2(obj, name, type.id, space.id, h5p_default(), h5p_default()), H5Aclose);
  check(attr.id >= 0 && H5Awrite(attr.id, type.id, value.empty() ? " " : value.data()) >= 0, path,
        std::string("attribute ") + name);
}

void write_numbers(hid_t group, const std::string& name, const std::vector<double>& v,
                   const std::string& path) {
  const hsize_t n = v.size();
  H5Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  H5Handle ds(
      H5Dcreate2(group, name.c_str(), h5t_double(), space.id, h5p_default(), h5p_default(), h5p_default()),
      H5Dclose);
  check(ds.id >= 0 &&
            (n == 0 || H5Dwrite(ds.id, h5t_double(), h5s_all(), h5s_all(), h5p_default(), v.data()) >= 0),
        path, "dataset " + name);
}

void write_ints(hid_t group, const std::string& name, const std::vector<long long>& v,
                const std::string& path) {
  const hsize_t n = v.size();
  std::vector<int64_t> data(v.begin(), v.end());
  H5Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  H5Handle ds(
      H5Dcreate2(group, name.c_str(), h5t_int64(), space.id, h5p_default(), h5p_default(), h5p_default()),
      H5Dclose);
  check(ds.id >= 0 &&
            (n == 0 || H5Dwrite(ds.id, h5t_int64(), h5s_all(), h5s_all(), h5p_default(), data.data()) >= 0),
        path, "dataset " + name);
}

void write_strings(hid_t group, const std::string& name, const std::vector<std::string>& v,
                   const std::string& path) {
  const hsize_t n = v.size();
  H5Handle type(H5Tcopy(h5t_c_s1()), H5Tclose);
  check(type.id >= 0 && H5Tset_size(type.id, h5t_variable()) >= 0 && H5Tset_cset(type.id, H5T_CSET_UTF8) >= 0,
        path, "string type");
  std::vector<const char*> ptrs;
  for (const auto& s : v)
    ptrs.push_back(s.c_str());
  H5Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  H5Handle ds(H5Dcreate2(group, name.c_str(), type.id, space.id, h5p_default(), h5p_default(), h5p_default()),
              H5Dclose);
  check(ds.id >= 0 &&
            (n == 0 || H5Dwrite(ds.id, type.id, h5s_all(), h5s_all(), h5p_default(), ptrs.data()) >= 0),
        path, "dataset " + name);
}

} // namespace

void write_sweep_h5(const std::string& path, const SweepSpec& spec, const std::vector<SweepRow>& in_rows) {
  std::vector<SweepRow> rows = in_rows;
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.case_index < b.case_index; });
  const std::string& tmp = path; // the file is built in memory (h5_image.hpp)
  std::string image;
  {
    H5Handle file(create_h5_in_memory(path), H5Fclose);
    check(file.id >= 0, tmp, "file creation");
    write_string_attribute(file.id, "format", "indentlab-sweep", tmp);
    {
      const int64_t version = 1;
      H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
      H5Handle attr(H5Acreate2(file.id, "version", h5t_int64(), space.id, h5p_default(), h5p_default()),
                    H5Aclose);
      check(attr.id >= 0 && H5Awrite(attr.id, h5t_int64(), &version) >= 0, tmp, "attribute version");
    }
    write_string_attribute(file.id, "spec_json", spec.document.dump(), tmp);
    std::string cols;
    for (const auto& c : sweep_columns(spec))
      cols += (cols.empty() ? "" : ",") + c;
    write_string_attribute(file.id, "columns", cols, tmp);
    H5Handle g(H5Gcreate2(file.id, "results", h5p_default(), h5p_default(), h5p_default()), H5Gclose);
    check(g.id >= 0, tmp, "group /results");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<long long> cases, steps;
    for (const auto& r : rows) {
      cases.push_back(r.case_index);
      steps.push_back(r.steps ? *r.steps : -1);
    }
    write_ints(g.id, "case", cases, tmp);
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      std::vector<std::string> text;
      for (const auto& r : rows)
        text.push_back(a < r.values.size() ? r.values[a] : "");
      if (spec.axes[a].numeric()) {
        std::vector<double> v;
        for (const auto& t : text)
          v.push_back(t.empty() ? nan : std::strtod(t.c_str(), nullptr));
        write_numbers(g.id, spec.axes[a].key, v, tmp);
      } else {
        write_strings(g.id, spec.axes[a].key, text, tmp);
      }
    }
    auto numbers = [&](auto get) {
      std::vector<double> v;
      for (const auto& r : rows)
        v.push_back(get(r).value_or(nan));
      return v;
    };
    auto strings = [&](auto get) {
      std::vector<std::string> v;
      for (const auto& r : rows)
        v.push_back(get(r));
      return v;
    };
    write_numbers(g.id, "contact_speed", numbers([](const SweepRow& r) { return r.contact_speed; }), tmp);
    write_numbers(g.id, "contact_speed_reference",
                  numbers([](const SweepRow& r) { return r.contact_speed_reference; }), tmp);
    write_numbers(g.id, "contact_speed_error",
                  numbers([](const SweepRow& r) { return r.contact_speed_error; }), tmp);
    write_strings(g.id, "regime", strings([](const SweepRow& r) { return r.regime; }), tmp);
    if (std::any_of(rows.begin(), rows.end(), [](const SweepRow& r) { return r.sliding_regime.has_value(); }))
      write_strings(g.id, "sliding_regime",
                    strings([](const SweepRow& r) { return r.sliding_regime.value_or(""); }), tmp);
    write_numbers(g.id, "load", numbers([](const SweepRow& r) { return r.load; }), tmp);
    write_numbers(g.id, "dx", numbers([](const SweepRow& r) { return r.dx; }), tmp);
    write_ints(g.id, "steps", steps, tmp);
    write_numbers(g.id, "wall_seconds",
                  numbers([](const SweepRow& r) { return std::optional<double>(r.wall_seconds); }), tmp);
    write_strings(g.id, "status", strings([](const SweepRow& r) { return r.status; }), tmp);
    write_strings(g.id, "message", strings([](const SweepRow& r) { return r.message; }), tmp);
    image = h5_file_image(file.id, path);
  }
  write_file_atomically(path, image, PartialName::PerProcess);
}

} // namespace indentlab
