/// @file io/hdf5_write.cpp
/// Writing HDF5 objects for the run file (see hdf5_write.hpp).

#include "io/hdf5_write.hpp"

#include <algorithm>
#include <cstdint>

namespace indentlab::h5 {

Hid string_type(std::size_t size, const std::string& path) {
  Hid type = make(H5Tcopy(c_s1()), H5Tclose, path, "H5Tcopy(string type)");
  check(H5Tset_size(type.get(), std::max<std::size_t>(size, 1)), path, "H5Tset_size");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), path, "H5Tset_strpad");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, "H5Tset_cset");
  return type;
}

Hid scalar_space(const std::string& path) {
  return make(H5Screate(H5S_SCALAR), H5Sclose, path, "H5Screate(scalar)");
}

/// Writes (creating or overwriting) a scalar attribute.
void write_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
                const std::string& path) {
  const std::string what = "attribute '" + name + "'";
  const htri_t exists = H5Aexists(obj, name.c_str());
  if (exists < 0) fail(path, "H5Aexists " + what);
  if (exists > 0) check(H5Adelete(obj, name.c_str()), path, "H5Adelete " + what);
  Hid space = scalar_space(path);
  Hid attr = make(H5Acreate2(obj, name.c_str(), file_type, space.get(), h5_default(), h5_default()), H5Aclose,
                  path, "H5Acreate2 " + what);
  check(H5Awrite(attr.get(), mem_type, value), path, "H5Awrite " + what);
  check(attr.reset(), path, "H5Aclose " + what);
}

void write_attr_double(hid_t obj, const std::string& name, double v, const std::string& path) {
  write_attr(obj, name, ieee_f64(), native_double(), &v, path);
}
void write_attr_int(hid_t obj, const std::string& name, int v, const std::string& path) {
  write_attr(obj, name, std_i32(), native_int(), &v, path);
}
void write_attr_int64(hid_t obj, const std::string& name, long v, const std::string& path) {
  const std::int64_t v64 = v;
  write_attr(obj, name, std_i64(), native_int64(), &v64, path);
}
/// Overwrites an existing scalar attribute of the same type in place: no
/// space is allocated, so a full file system cannot fail it half-way.
void update_attr(hid_t obj, const std::string& name, hid_t mem_type, const void* value,
                 const std::string& path) {
  const std::string what = "attribute '" + name + "'";
  Hid attr = make(H5Aopen(obj, name.c_str(), h5_default()), H5Aclose, path, "H5Aopen " + what);
  check(H5Awrite(attr.get(), mem_type, value), path, "H5Awrite " + what);
  check(attr.reset(), path, "H5Aclose " + what);
}

void write_attr_string(hid_t obj, const std::string& name, const std::string& v, const std::string& path) {
  Hid type = string_type(v.size(), path);
  std::string buf = v;
  if (buf.empty()) buf.push_back('\0');
  write_attr(obj, name, type.get(), type.get(), buf.data(), path);
}

/// Scalar fixed-length string dataset.
void write_string_dataset(hid_t loc, const std::string& name, const std::string& v, const std::string& path) {
  const std::string what = "dataset '" + name + "'";
  Hid type = string_type(v.size(), path);
  Hid space = scalar_space(path);
  Hid dset =
      make(H5Dcreate2(loc, name.c_str(), type.get(), space.get(), h5_default(), h5_default(), h5_default()),
           H5Dclose, path, "H5Dcreate2 " + what);
  std::string buf = v;
  if (buf.empty()) buf.push_back('\0');
  check(H5Dwrite(dset.get(), type.get(), h5_all(), h5_all(), h5_default(), buf.data()), path,
        "H5Dwrite " + what);
}

/// Fixed-size 1-D float64 dataset.
void write_vector(hid_t loc, const std::string& name, const std::vector<double>& v, const std::string& path) {
  const std::string what = "dataset '" + name + "'";
  const hsize_t dims[1] = {v.size()};
  Hid space = make(H5Screate_simple(1, dims, nullptr), H5Sclose, path, "H5Screate_simple " + what);
  Hid dset =
      make(H5Dcreate2(loc, name.c_str(), ieee_f64(), space.get(), h5_default(), h5_default(), h5_default()),
           H5Dclose, path, "H5Dcreate2 " + what);
  if (!v.empty())
    check(H5Dwrite(dset.get(), native_double(), h5_all(), h5_all(), h5_default(), v.data()), path,
          "H5Dwrite " + what);
}

Hid make_group(hid_t loc, const std::string& name, const std::string& path, bool track_order) {
  Hid gcpl = make(H5Pcreate(group_create_class()), H5Pclose, path, "H5Pcreate(group)");
  if (track_order)
    check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), path,
          "H5Pset_link_creation_order");
  return make(H5Gcreate2(loc, name.c_str(), h5_default(), gcpl.get(), h5_default()), H5Gclose, path,
              "H5Gcreate2 group '" + name + "'");
}

/// Extendible dataset: first dimension unlimited (initially 0), the others
/// given by `row` (may be empty for 1-D). Chunk: `chunk_rows` x row.
/// cache_chunks = false: no chunk cache, each H5Dwrite writes (and
/// compresses) its chunks before it returns.
Hid make_extendible(hid_t loc, const std::string& name, hid_t file_type, const std::vector<hsize_t>& row,
                    hsize_t chunk_rows, bool deflate, const std::string& path, bool cache_chunks) {
  const std::string what = "dataset '" + name + "'";
  std::vector<hsize_t> dims{0}, maxdims{h5_unlimited()}, chunk{std::max<hsize_t>(chunk_rows, 1)};
  for (hsize_t d : row) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(std::max<hsize_t>(d, 1));
  }
  const int rank = static_cast<int>(dims.size());
  Hid space =
      make(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose, path, "H5Screate_simple " + what);
  Hid dcpl = make(H5Pcreate(dataset_create_class()), H5Pclose, path, "H5Pcreate(dataset)");
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), path, "H5Pset_chunk " + what);
  if (deflate) {
    // Shuffle (bytes of equal significance together) before deflate at
    // level 1: for the float snapshots 20 % smaller and 30 % less CPU than
    // deflate alone (docs/engineering/performance.md, "The cost of the output").
    check(H5Pset_shuffle(dcpl.get()), path, "H5Pset_shuffle " + what);
    check(H5Pset_deflate(dcpl.get(), 1), path, "H5Pset_deflate " + what);
  }
  Hid dapl = make(H5Pcreate(dataset_access_class()), H5Pclose, path, "H5Pcreate(dataset access)");
  if (!cache_chunks) check(H5Pset_chunk_cache(dapl.get(), 1, 0, 1.0), path, "H5Pset_chunk_cache " + what);
  return make(H5Dcreate2(loc, name.c_str(), file_type, space.get(), h5_default(), dcpl.get(), dapl.get()),
              H5Dclose, path, "H5Dcreate2 " + what);
}

/// Appends one row (row_size values of mem_type) at index `rows` of an
/// extendible dataset of rank `rank` (row dims = `row`).
void append_rows(hid_t dset, const std::vector<hsize_t>& row, hsize_t rows, hsize_t count, hid_t mem_type,
                 const void* data, const std::string& path, const std::string& name) {
  const std::string what = "dataset '" + name + "'";
  std::vector<hsize_t> ext{rows + count}, start{rows}, counts{count};
  for (hsize_t d : row) {
    ext.push_back(d);
    start.push_back(0);
    counts.push_back(d);
  }
  const int rank = static_cast<int>(ext.size());
  check(H5Dset_extent(dset, ext.data()), path, "H5Dset_extent " + what);
  Hid fspace = make(H5Dget_space(dset), H5Sclose, path, "H5Dget_space " + what);
  check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, counts.data(), nullptr),
        path, "H5Sselect_hyperslab " + what);
  Hid mspace =
      make(H5Screate_simple(rank, counts.data(), nullptr), H5Sclose, path, "H5Screate_simple " + what);
  check(H5Dwrite(dset, mem_type, mspace.get(), fspace.get(), h5_default(), data), path, "H5Dwrite " + what);
}

void append_row(hid_t dset, const std::vector<hsize_t>& row, hsize_t rows, hid_t mem_type, const void* data,
                const std::string& path, const std::string& name) {
  append_rows(dset, row, rows, 1, mem_type, data, path, name);
}

/// Appends one row, already filtered (all of the dataset's filters applied),
/// as the chunk at index `rows` (the chunk holds exactly one row).
void append_chunk(hid_t dset, const std::vector<hsize_t>& row, hsize_t rows,
                  const std::vector<unsigned char>& bytes, const std::string& path, const std::string& name) {
  const std::string what = "dataset '" + name + "'";
  std::vector<hsize_t> ext{rows + 1}, offset{rows};
  for (hsize_t d : row) {
    ext.push_back(d);
    offset.push_back(0);
  }
  check(H5Dset_extent(dset, ext.data()), path, "H5Dset_extent " + what);
  check(H5Dwrite_chunk(dset, h5_default(), 0, offset.data(), bytes.size(), bytes.data()), path,
        "H5Dwrite_chunk " + what);
}

bool deflate_available() {
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0 || H5Zfilter_avail(H5Z_FILTER_SHUFFLE) <= 0) return false;
  unsigned config = 0;
  if (H5Zget_filter_info(H5Z_FILTER_DEFLATE, &config) < 0) return false;
  return (config & H5Z_FILTER_CONFIG_ENCODE_ENABLED) != 0;
}

} // namespace indentlab::h5
