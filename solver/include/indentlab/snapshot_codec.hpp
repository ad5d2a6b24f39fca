#pragma once
/// @file snapshot_codec.hpp
/// Snapshots compressed away from the run file's writer (docs/engineering/output.md,
/// "Who compresses"): the bytes HDF5's own filters would store, made without HDF5.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace indentlab {

/// One snapshot made ready for the file away from the writer's thread
/// (compress_snapshot): each field's ny*nx floats, and the same bytes as
/// the snapshot datasets' filters store them (HDF5's shuffle, then zlib's
/// compress2 at level 1, what HDF5's deflate filter calls).
struct CompressedSnapshot {
  double t = 0;
  std::vector<std::string> names;
  std::vector<std::vector<float>> values;         ///< the fields as given
  std::vector<std::vector<unsigned char>> chunks; ///< values[k] shuffled and deflated
};

/// Compresses fields one after another on one thread, into buffers it
/// keeps: the shuffled bytes (4 bytes a float) and zlib's output (grown
/// by quarters to the largest compressed field seen), so that a field costs no
/// zero-filling and no fresh pages but for the chunk it returns. Not
/// thread-safe: one per thread (SnapshotCompressor's workers each own one).
class FieldCompressor {
public:
  /// The chunk HDF5's filters store for `field` (no HDF5 call): HDF5's
  /// shuffle filter for 4-byte elements (H5Zshuffle.c: byte j of element
  /// i goes to j * n + i), then deflated as zlib's compress2 at level 1
  /// does it (H5Zdeflate.c's call), exactly the compressed size long.
  /// Throws std::bad_alloc when zlib or a buffer cannot get memory,
  /// IoError on any other zlib error.
  std::vector<unsigned char> compress(const std::vector<float>& field);
  /// Bytes the buffers hold between fields: 4 n for the largest field so
  /// far (n floats), and for zlib's output at most the larger of n / 2 and
  /// 1.25 times the largest compressed field, never more than zlib's
  /// compressBound(4 n).
  std::size_t held_bytes() const { return shuffled_size_ + deflated_size_; }

private:
  std::unique_ptr<unsigned char[]> shuffled_, deflated_;
  std::size_t shuffled_size_ = 0, deflated_size_ = 0; ///< bytes allocated
};

/// HDF5's shuffle for 4-byte elements of `n` floats: `out` (4 n bytes)
/// gets byte j of src[i] at j * n + i (byte 0 the lowest in memory).
void shuffle4(const float* src, std::size_t n, unsigned char* out) noexcept;

/// Shuffles and deflates each field on the calling thread (no HDF5 call:
/// safe on any thread). Throws std::bad_alloc when zlib or the buffers
/// cannot get memory.
CompressedSnapshot compress_snapshot(double t, std::vector<std::string> names,
                                     std::vector<std::vector<float>> values);

} // namespace indentlab
