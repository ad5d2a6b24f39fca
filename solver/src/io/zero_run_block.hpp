#pragma once
/// @file zero_run_block.hpp
/// A deflate bit writer and the one compressed block that codes the byte
/// planes of a shuffled snapshot field which are random stretches between
/// zero runs (internal to solver/src/io/: zlib_planes.cpp's, for the planes
/// stored_planes.hpp finds; docs/engineering/output.md, "Part-zero
/// planes").
///
/// The block (RFC 1951, 3.2.3 and 3.2.7): BFINAL, BTYPE 10 (dynamic
/// Huffman codes), a code table that is always the same but for one
/// literal, then every byte of the input as a literal, except the zero runs
/// of at least kMinZeroRun bytes, then the end-of-block code. A zero run
/// of L bytes is the literal 0 and L - 1 bytes of matches at distance 1
/// (3.2.5): (L - 1) / 258 matches of length 258, and the remainder r as one
/// match of length r when r >= 3 or as r literal zeros.
///
/// The code table (3.2.2, canonical codes from the code lengths):
///  - literal/length alphabet, HLIT 29 (all 286 codes): every literal 8
///    bits but one, `rare`, of 9 bits; length 258 (code 285) 10 bits;
///    codes 281-283 (lengths 131-226, the likeliest remainders of long
///    runs) 14 bits; the end of block and the other 26 length codes 15
///    bits (the Kraft sum exactly 1: 255/256 + 1/512 + 1/1024 + 3/16384
///    + 26/32768);
///  - distance alphabet, HDIST 0: the one code of distance 1, of 1 bit, as
///    3.2.7 asks for a single distance code;
///  - the code lengths (3.2.7), HCLEN 15 (all 19), run-length coded with
///    code 16 (repeat the last length 3-6 times) in a code-length code of
///    16: 1 bit, 8: 2 bits, 9, 14 and 15: 4 bits, 1 and 10: 5 bits.
/// A random byte costs its 8 bits (the rare one 9, so about 1/256 bit a
/// byte over storing it); a run of 700 zeros 8 + 2 x 11 + 14 + 5 + 1 = 50
/// bits.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace indentlab {

/// Zero runs shorter than this go out as literals: a run of 4 as the
/// literal 0 and a match of 3 takes 8 + 15 + 1 = 24 bits against the 32 of
/// its literals, a run of 3 as many either way.
inline constexpr std::size_t kMinZeroRun = 4;

/// Writes bits into a byte buffer least significant bit first (RFC 1951,
/// 3.1.1): Huffman codes are given already bit-reversed. Once 32 bits are
/// held the accumulator is stored 8 bytes at a time, so the buffer must
/// hold 8 bytes past the last whole word written (zero_run_block_bound
/// counts them); a writer that never holds 32 bits writes only its bytes.
/// Does not own the buffer.
class BitWriter {
public:
  explicit BitWriter(unsigned char* out) noexcept : out_(out) {}

  /// Appends the low `count` bits of `bits` (count <= 32, higher bits 0).
  void put(std::uint32_t bits, unsigned count) noexcept {
    acc_ |= std::uint64_t{bits} << filled_;
    filled_ += count;
    if (filled_ >= 32) {
      store();
      out_ += 4;
      acc_ >>= 32;
      filled_ -= 32;
    }
  }

  /// Pads with zero bits to the next byte boundary and writes out the
  /// bytes held, no more; returns where the next byte goes.
  unsigned char* align() noexcept {
    for (; filled_ > 0; filled_ = filled_ > 8 ? filled_ - 8 : 0) {
      *out_++ = static_cast<unsigned char>(acc_);
      acc_ >>= 8;
    }
    return out_;
  }

private:
  void store() noexcept {
    unsigned char b[8];
    for (int k = 0; k < 8; ++k)
      b[k] = static_cast<unsigned char>(acc_ >> (8 * k));
    std::memcpy(out_, b, 8);
  }

  unsigned char* out_;
  std::uint64_t acc_ = 0;
  unsigned filled_ = 0;
};

/// Bytes the zero-run block of `bytes` bytes holding `rare_count` rare
/// literals can take at most: the header and the end of block (under 40
/// bytes), 8 bits a byte (a literal's, and no more a byte for a run: 24
/// bits for 4 zeros, 8 + 21 at most for 5-258, 11 a byte more of 258),
/// a bit more for each rare literal, and the writer's 8 bytes of slack.
std::size_t zero_run_block_bound(std::size_t bytes, std::size_t rare_count) noexcept;

/// The literal to give 9 bits: the rarest nonzero byte value (the lowest
/// of the rarest) in `histogram`, the count of each of the 256 byte values
/// outside the zero runs.
unsigned char rarest_literal(const std::uint32_t* histogram) noexcept;

/// Writes the block above of the `bytes` bytes at `in` with `rare` as the
/// 9-bit literal, BFINAL set when `final`, from the writer's bit position,
/// and ends after its end-of-block code (not on a byte boundary).
/// Deterministic.
void write_zero_run_block(BitWriter& w, const unsigned char* in, std::size_t bytes, unsigned char rare,
                          bool final) noexcept;

/// The length of the run of zero bytes at p, of at most `n`.
std::size_t zero_run_length(const unsigned char* p, std::size_t n) noexcept;

} // namespace indentlab
