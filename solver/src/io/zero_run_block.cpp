/// @file io/zero_run_block.cpp
/// The zero-run block (zero_run_block.hpp, which gives the format and its
/// code table).

#include "zero_run_block.hpp"

#include <array>

namespace indentlab {

namespace {

/// Literal/length codes 0-285 and the one distance code: 287 code lengths
/// (RFC 1951, 3.2.7: HLIT + 257 then HDIST + 1 of them).
constexpr int kLitLenCodes = 286;
constexpr int kEndOfBlock = 256;
constexpr int kLength258 = 285;

/// RFC 1951, 3.2.5: the first length of each length code 257-284 and its
/// extra bits.
constexpr std::array<std::uint16_t, 28> kLengthBase = {3,  4,  5,  6,   7,   8,   9,   10, 11, 13,
                                                       15, 17, 19, 23,  27,  31,  35,  43, 51, 59,
                                                       67, 83, 99, 115, 131, 163, 195, 227};
constexpr std::array<std::uint8_t, 28> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2,
                                                       2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5};

/// The code-length code (3.2.7): its lengths by code-length symbol 0-18,
/// and the order HCLEN's lengths go out in.
constexpr std::array<std::uint8_t, 19> kCodeLengthLengths = {0, 5, 0, 0, 0, 0, 0, 0, 2, 4,
                                                             5, 0, 0, 0, 4, 4, 1, 0, 0};
constexpr std::array<std::uint8_t, 19> kCodeLengthOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                           11, 4,  12, 3, 13, 2, 14, 1, 15};

/// `bits` reversed in its low `count` bits: Huffman codes go out most
/// significant bit first (3.1.1).
std::uint32_t reversed(std::uint32_t bits, unsigned count) noexcept {
  std::uint32_t r = 0;
  for (unsigned k = 0; k < count; ++k)
    r |= ((bits >> k) & 1u) << (count - 1 - k);
  return r;
}

/// The canonical codes of `count` code lengths (3.2.2), bit-reversed for
/// the writer; a length of 0 gets no code.
template <std::size_t N>
std::array<std::uint32_t, N> canonical_codes(const std::array<std::uint8_t, N>& lengths) noexcept {
  std::array<std::uint32_t, 16> count{}, next{};
  for (const std::uint8_t l : lengths)
    ++count[l];
  count[0] = 0;
  std::uint32_t code = 0;
  for (unsigned bits = 1; bits < 16; ++bits) {
    code = (code + count[bits - 1]) << 1;
    next[bits] = code;
  }
  std::array<std::uint32_t, N> codes{};
  for (std::size_t s = 0; s < N; ++s)
    if (lengths[s] != 0) codes[s] = reversed(next[lengths[s]]++, lengths[s]);
  return codes;
}

/// The literal/length code lengths of the table, `rare` the 9-bit literal.
std::array<std::uint8_t, kLitLenCodes> litlen_lengths(unsigned char rare) noexcept {
  std::array<std::uint8_t, kLitLenCodes> l{};
  for (int s = 0; s < 256; ++s)
    l[s] = 8;
  l[rare] = 9;
  for (int s = kEndOfBlock; s < kLength258; ++s)
    l[s] = 15;
  for (int s = 281; s <= 283; ++s)
    l[s] = 14;
  l[kLength258] = 10;
  return l;
}

/// Writes `value` as a code length `times` times (3.2.7): once, then code
/// 16 for 3-6 repeats while at least 3 remain, the last one or two again
/// as the length itself.
void put_lengths(BitWriter& w, const std::array<std::uint32_t, 19>& cl, unsigned value,
                 unsigned times) noexcept {
  w.put(cl[value], kCodeLengthLengths[value]);
  unsigned left = times - 1;
  while (left >= 3) {
    const unsigned repeat = left < 6 ? left : 6;
    w.put(cl[16] | ((repeat - 3) << kCodeLengthLengths[16]), kCodeLengthLengths[16] + 2u);
    left -= repeat;
  }
  for (; left > 0; --left)
    w.put(cl[value], kCodeLengthLengths[value]);
}

/// The block's header (3.2.7) after BFINAL and BTYPE: HLIT, HDIST, HCLEN,
/// the code-length code's lengths, then the 287 code lengths.
void put_table(BitWriter& w, const std::array<std::uint8_t, kLitLenCodes>& lengths) noexcept {
  w.put(kLitLenCodes - 257, 5);
  w.put(0, 5);
  w.put(19 - 4, 4);
  for (const std::uint8_t s : kCodeLengthOrder)
    w.put(kCodeLengthLengths[s], 3);
  const std::array<std::uint32_t, 19> cl = canonical_codes(kCodeLengthLengths);
  for (int s = 0; s < kLitLenCodes;) {
    int e = s;
    while (e < kLitLenCodes && lengths[e] == lengths[s])
      ++e;
    put_lengths(w, cl, lengths[s], static_cast<unsigned>(e - s));
    s = e;
  }
  put_lengths(w, cl, 1, 1);
}

/// The codes of a match of length `len` (3-258) at distance 1, as one
/// string of bits: the length code, its extra bits, the 1-bit distance
/// code 0.
struct MatchCode {
  std::uint32_t bits;
  unsigned count;
};
MatchCode match_code(unsigned len, const std::array<std::uint32_t, kLitLenCodes>& codes,
                     const std::array<std::uint8_t, kLitLenCodes>& lengths) noexcept {
  if (len == 258) return {codes[kLength258], lengths[kLength258] + 1u};
  unsigned k = 27;
  while (kLengthBase[k] > len)
    --k;
  const unsigned sym = 257 + k;
  const unsigned extra = kLengthExtra[k];
  return {codes[sym] | ((len - kLengthBase[k]) << lengths[sym]), lengths[sym] + extra + 1u};
}

} // namespace

std::size_t zero_run_block_bound(std::size_t bytes, std::size_t rare_count) noexcept {
  return 40 + bytes + (rare_count + 7) / 8 + 8;
}

unsigned char rarest_literal(const std::uint32_t* histogram) noexcept {
  int rare = 1;
  for (int c = 2; c < 256; ++c)
    if (histogram[c] < histogram[rare]) rare = c;
  return static_cast<unsigned char>(rare);
}

std::size_t zero_run_length(const unsigned char* p, std::size_t n) noexcept {
  std::size_t k = 0;
  while (k + 8 <= n) {
    std::uint64_t word;
    std::memcpy(&word, p + k, 8);
    if (word != 0) break;
    k += 8;
  }
  while (k < n && p[k] == 0)
    ++k;
  return k;
}

void write_zero_run_block(BitWriter& w, const unsigned char* in, std::size_t bytes, unsigned char rare,
                          bool final) noexcept {
  const std::array<std::uint8_t, kLitLenCodes> lengths = litlen_lengths(rare);
  const std::array<std::uint32_t, kLitLenCodes> codes = canonical_codes(lengths);
  // BFINAL, then BTYPE 10 (3.2.3), least significant bit first.
  w.put((final ? 1u : 0u) | (2u << 1), 3);
  put_table(w, lengths);
  const MatchCode full = match_code(258, codes, lengths);
  std::size_t i = 0;
  while (i < bytes) {
    const void* zero = std::memchr(in + i, 0, bytes - i);
    const std::size_t next =
        zero ? static_cast<std::size_t>(static_cast<const unsigned char*>(zero) - in) : bytes;
    for (; i < next; ++i)
      w.put(codes[in[i]], lengths[in[i]]);
    if (i == bytes) break;
    const std::size_t run = zero_run_length(in + i, bytes - i);
    i += run;
    if (run < kMinZeroRun) {
      for (std::size_t k = 0; k < run; ++k)
        w.put(codes[0], lengths[0]);
      continue;
    }
    // The literal 0, then the other run - 1 zeros copied from one byte
    // back (3.2.5: a match may overlap the bytes it writes).
    w.put(codes[0], lengths[0]);
    std::size_t left = run - 1;
    for (; left >= 258; left -= 258)
      w.put(full.bits, full.count);
    if (left >= 3) {
      const MatchCode m = match_code(static_cast<unsigned>(left), codes, lengths);
      w.put(m.bits, m.count);
    } else {
      for (; left > 0; --left)
        w.put(codes[0], lengths[0]);
    }
  }
  w.put(codes[kEndOfBlock], lengths[kEndOfBlock]);
}

} // namespace indentlab
