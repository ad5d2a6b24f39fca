#pragma once
/// @file stored_planes.hpp
/// Which byte planes of a shuffled snapshot field deflate cannot shrink
/// (internal to solver/src/io/: FieldCompressor's). The low mantissa bytes
/// of a field the waves fill are next to random; deflate spends time on
/// them to make them no smaller, so they go out as stored deflate blocks
/// (zlib_planes.hpp) and only the rest is deflated
/// (docs/engineering/output.md, "Who compresses").

#include <cstddef>
#include <cstdint>

namespace indentlab {

/// Planes shorter than this are always deflated: the entropy below is
/// estimated low on few bytes (by about 255 / (2 n ln 2) bits a byte for n
/// uniform bytes, with a spread of about 16 / n: 7.978 +- 0.002 at
/// 8192, clear of the 7.95 asked), and a few kB deflate in microseconds.
inline constexpr std::size_t kMinStoredPlaneBytes = 8192;

/// True when the `n` bytes at `plane` look incompressible to deflate: at
/// least kMinStoredPlaneBytes bytes, at most three times as many bytes
/// equal to the byte before as uniform random bytes have (1 in 256; deflate's
/// matches feed on such runs and local repeats), and an order-0 entropy
/// (-sum p_c log2 p_c over the byte histogram, the bound of a Huffman code
/// of single bytes) of at least 7.95 bits a byte. Reads the whole plane
/// (the repeats first, vectorised, so a mostly-zero plane is refused
/// after that pass). Deterministic: the same bytes give the same answer.
bool plane_looks_incompressible(const unsigned char* plane, std::size_t n) noexcept;

/// True when the `n` bytes at `plane` are random stretches between zero
/// runs: at least one run of kMinZeroRun zero bytes or more
/// (zero_run_block.hpp), and the bytes outside such runs pass the test
/// above (at least kMinStoredPlaneBytes of them, at most 3/256 repeats
/// of the byte before within a stretch, at least 7.95 bits a byte). Such a
/// plane goes out in the zero-run block, its stretches as literals of
/// their own 8 bits and its runs as matches. Its byte histogram outside
/// the runs goes to `histogram` (256 counts) when it passes.
/// Deterministic.
bool plane_is_random_between_zero_runs(const unsigned char* plane, std::size_t n,
                                       std::uint32_t* histogram) noexcept;

/// How the leading planes of a shuffled field go out.
struct LeadingPlanes {
  /// Planes 0 .. count - 1 are raw (stored or zero-run coded), the rest
  /// deflated by libdeflate.
  std::size_t count = 0;
  /// For each raw plane: true when it is random between zero runs (the
  /// zero-run block), false when it looks incompressible whole (stored).
  bool zero_runs[4] = {};
  /// The byte counts outside the zero runs, over the zero-run planes.
  std::uint32_t histogram[256] = {};
};

/// The leading planes (0, 1, ... of the four n-byte planes at `shuffled`)
/// that look incompressible whole (stored) or are random between zero runs
/// (coded in the zero-run block), stopping at the first that is neither.
LeadingPlanes leading_raw_planes(const unsigned char* shuffled, std::size_t n) noexcept;

/// How many leading planes (0, 1, ... of the four n-byte planes at
/// `shuffled`, HDF5's shuffle of n floats: plane 0 the lowest byte of
/// each) look incompressible, stopping at the first that does not: the
/// planes a zlib stream can store before one deflate stream of the rest
/// (zlib_planes.hpp). 0 to 4.
std::size_t leading_stored_planes(const unsigned char* shuffled, std::size_t n) noexcept;

} // namespace indentlab
