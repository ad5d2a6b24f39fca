#pragma once
/// @file snapshot_codec.hpp
/// Snapshots compressed away from the run file's writer (docs/engineering/output.md,
/// "Who compresses"): the chunks of the snapshot datasets, shuffled and deflated as
/// their HDF5 filters declare, made without HDF5.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

struct libdeflate_compressor;

namespace indentlab {

/// One snapshot made ready for the file away from the writer's thread
/// (compress_snapshot): each field's ny*nx floats, and each as its chunk
/// (HDF5's shuffle, then a zlib stream at the fastest level: what the snapshot
/// datasets' shuffle and deflate filters read back as those floats).
struct CompressedSnapshot {
  double t = 0;
  std::vector<std::string> names;
  std::vector<std::vector<float>> values;         ///< the fields as given
  std::vector<std::vector<unsigned char>> chunks; ///< values[k] shuffled and deflated
};

/// Compresses fields one after another on one thread, into buffers it
/// keeps: the shuffled bytes (4 bytes a float) and the deflate stream
/// (libdeflate's bound for the largest field seen), so that a field costs
/// no zero-filling and no fresh pages but for the chunk it returns. Not
/// thread-safe: one per thread (SnapshotCompressor's workers each own one).
class FieldCompressor {
public:
  FieldCompressor();
  ~FieldCompressor();
  FieldCompressor(const FieldCompressor&) = delete;
  FieldCompressor& operator=(const FieldCompressor&) = delete;

  /// The chunk of `field` for a dataset with HDF5's shuffle and deflate
  /// filters (no HDF5 call): HDF5's shuffle for 4-byte elements
  /// (H5Zshuffle.c: byte j of element i goes to j * n + i), then one zlib
  /// stream (RFC 1950) of those bytes, exactly its size long, whose header
  /// says the fastest level; HDF5's deflate filter inflates it to the
  /// shuffled bytes. The leading byte planes that look incompressible
  /// (leading_raw_planes in src/io/stored_planes.hpp: the low mantissa
  /// bytes of a field the waves fill) go in it as stored deflate blocks,
  /// or, when they are random stretches between zero runs (the waves not
  /// yet everywhere), as literals and zero-run matches in one compressed
  /// block of a fixed code (src/io/zero_run_block.hpp); the rest as
  /// libdeflate's deflate at level 1 (src/io/zlib_planes.hpp); with no such
  /// plane, it is libdeflate's zlib stream of the whole at level 1.
  /// Deterministic: the same field gives the same bytes. Throws
  /// std::bad_alloc when a buffer or the compressor cannot get memory.
  std::vector<unsigned char> compress(const std::vector<float>& field);
  /// Bytes the buffers hold between fields: 4 n for the largest field so
  /// far (n floats) and the largest bound of a stream so far
  /// (zlib_raw_planes_bound; with no raw plane libdeflate_zlib_compress_bound:
  /// 4 n, 5 bytes a block of at least 5000 bytes, and a header: about 1.001
  /// times 4 n).
  std::size_t held_bytes() const { return shuffled_size_ + deflated_size_; }

private:
  struct DeflaterFree {
    void operator()(libdeflate_compressor* c) const noexcept;
  };
  std::unique_ptr<libdeflate_compressor, DeflaterFree> deflater_; ///< level 1, made at the first field
  std::unique_ptr<unsigned char[]> shuffled_, deflated_;
  std::size_t shuffled_size_ = 0, deflated_size_ = 0; ///< bytes allocated
};

/// HDF5's shuffle for 4-byte elements of `n` floats: `out` (4 n bytes)
/// gets byte j of src[i] at j * n + i (byte 0 the lowest in memory).
void shuffle4(const float* src, std::size_t n, unsigned char* out) noexcept;

/// Shuffles and deflates each field on the calling thread (no HDF5 call:
/// safe on any thread). Throws std::bad_alloc when the compressor or the buffers
/// cannot get memory.
CompressedSnapshot compress_snapshot(double t, std::vector<std::string> names,
                                     std::vector<std::vector<float>> values);

} // namespace indentlab
