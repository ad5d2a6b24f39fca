#pragma once
/// @file stored_chunk.hpp
/// The bytes HDF5 stores for one chunk of a snapshot field (after its
/// filters), read raw with H5Dread_chunk: what the tests of the snapshot
/// compression (test_output, test_snapshot_compressor) compare with HDF5's
/// own filter pipeline. No GoogleTest here.

#include <cstdint>
#include <string>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include <hdf5.h>

namespace indentlab::testing {

/// The raw (stored) bytes of chunk k of snapshots/<field> in the run file
/// at `path`, and its filter mask (0: every filter applied); empty if the
/// file, the dataset or the chunk cannot be read.
inline std::vector<unsigned char> stored_chunk(const std::string& path, const std::string& field, int k,
                                               std::uint32_t& mask) {
  std::vector<unsigned char> out;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t d = H5Dopen2(f, ("snapshots/" + field).c_str(), H5P_DEFAULT);
  const hsize_t offset[3] = {static_cast<hsize_t>(k), 0, 0};
  hsize_t size = 0;
  if (d >= 0 && H5Dget_chunk_storage_size(d, offset, &size) >= 0) {
    out.resize(size);
    if (H5Dread_chunk(d, H5P_DEFAULT, offset, &mask, out.data()) < 0) out.clear();
  }
  if (d >= 0) H5Dclose(d);
  H5Fclose(f);
  return out;
}

} // namespace indentlab::testing

#pragma GCC diagnostic pop
