#pragma once
/// @file io/hdf5_write.hpp
/// Writing HDF5 objects for the run file (internal to io/): attributes,
/// small datasets, groups and extendible (chunked) datasets grown a row or
/// a pre-filtered chunk at a time. `path` names the file in errors; every
/// failure throws IoError (H5CallError for a failed HDF5 call).

#include "io/hdf5.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace indentlab::h5 {

/// Fixed-length UTF-8 string type of exactly `size` bytes (null padded).
Hid string_type(std::size_t size, const std::string& path);
Hid scalar_space(const std::string& path);

/// Writes (creating or overwriting) a scalar attribute.
void write_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
                const std::string& path);
void write_attr_double(hid_t obj, const std::string& name, double v, const std::string& path);
void write_attr_int(hid_t obj, const std::string& name, int v, const std::string& path);
void write_attr_int64(hid_t obj, const std::string& name, long v, const std::string& path);
void write_attr_string(hid_t obj, const std::string& name, const std::string& v, const std::string& path);
/// Overwrites an existing scalar attribute of the same type in place: no
/// space is allocated, so a full file system cannot fail it half-way.
void update_attr(hid_t obj, const std::string& name, hid_t mem_type, const void* value,
                 const std::string& path);

/// Scalar fixed-length string dataset.
void write_string_dataset(hid_t loc, const std::string& name, const std::string& v, const std::string& path);
/// Fixed-size 1-D float64 dataset.
void write_vector(hid_t loc, const std::string& name, const std::vector<double>& v, const std::string& path);
/// A group; track_order: links indexed by creation order (the reader lists
/// snapshot and receiver fields in the order they were made).
Hid make_group(hid_t loc, const std::string& name, const std::string& path, bool track_order);

/// Extendible dataset: first dimension unlimited (initially 0), the others
/// given by `row` (may be empty for 1-D). Chunk: `chunk_rows` x row.
/// deflate: shuffle, then deflate at level 1. cache_chunks = false: no chunk
/// cache, each H5Dwrite writes (and compresses) its chunks before it returns.
Hid make_extendible(hid_t loc, const std::string& name, hid_t file_type, const std::vector<hsize_t>& row,
                    hsize_t chunk_rows, bool deflate, const std::string& path, bool cache_chunks = true);
/// Appends one row (the values of `row`'s shape, of mem_type) at index
/// `rows` of an extendible dataset; `name` is the dataset's for errors.
void append_row(hid_t dset, const std::vector<hsize_t>& row, hsize_t rows, hid_t mem_type, const void* data,
                const std::string& path, const std::string& name);
/// Appends `count` rows (count x the values of `row`'s shape, row after
/// row) at index `rows`: the dataset extended to rows + count in one call.
void append_rows(hid_t dset, const std::vector<hsize_t>& row, hsize_t rows, hsize_t count, hid_t mem_type,
                 const void* data, const std::string& path, const std::string& name);
/// Appends one row, already filtered (all of the dataset's filters applied),
/// as the chunk at index `rows` (the chunk holds exactly one row).
void append_chunk(hid_t dset, const std::vector<hsize_t>& row, hsize_t rows,
                  const std::vector<unsigned char>& bytes, const std::string& path, const std::string& name);
/// True when this HDF5 can encode with the shuffle and deflate filters.
bool deflate_available();

} // namespace indentlab::h5
