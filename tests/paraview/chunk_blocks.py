"""The leading deflate blocks of a snapshot chunk, read from the chunk's
bytes by RFC 1950/1951 alone (none of IndentLab's code), to tell which of
the snapshot compressor's paths made it (docs/engineering/output.md):

- "stored": a plane that looked incompressible, in stored blocks (BTYPE 00)
  right after the zlib header;
- "zero-run": planes random between zero runs, in one dynamic-Huffman block
  (BTYPE 10) of the compressor's own table: every literal 8 bits but one of
  9, one distance code (distance 1);
- anything else ends the leading blocks (libdeflate's stream of the rest).

    raw_blocks(chunk) -> [(kind, payload bytes), ...]

Only the leading blocks are decoded; the chunk as a whole is inflated by
zlib (HDF5's filter, h5py) elsewhere.
"""

# RFC 1951, 3.2.5: base lengths and extra bits of length codes 257..285,
# base distances and extra bits of distance codes 0..29.
LENGTH_BASE = [3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99,
               115, 131, 163, 195, 227, 258]
LENGTH_EXTRA = [0] * 8 + [1] * 4 + [2] * 4 + [3] * 4 + [4] * 4 + [5] * 4 + [0]
DIST_BASE = [1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025,
             1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577]
DIST_EXTRA = [0, 0, 0, 0] + [k // 2 for k in range(2, 28)]
# 3.2.7: the order in which the code length code's lengths are sent.
CLEN_ORDER = [16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15]


class Bits:
    """Deflate's bit order: least significant bit of each byte first."""

    def __init__(self, data, pos=0):
        self.data, self.pos = data, pos * 8

    def take(self, n):
        v = 0
        for k in range(n):
            byte = self.data[self.pos >> 3]
            v |= ((byte >> (self.pos & 7)) & 1) << k
            self.pos += 1
        return v

    def align(self):
        self.pos = (self.pos + 7) & ~7


def canonical(lengths):
    """3.2.2: the code of each symbol from its code length, as a dict
    (length, code) -> symbol, codes read most significant bit first."""
    counts = [0] * 16
    for n in lengths:
        if n:
            counts[n] += 1
    code, first = 0, [0] * 16
    for n in range(1, 16):
        code = (code + counts[n - 1]) << 1
        first[n] = code
    table = {}
    for sym, n in enumerate(lengths):
        if n:
            table[(n, first[n])] = sym
            first[n] += 1
    return table


def decode(bits, table):
    code, n = 0, 0
    while True:
        code = (code << 1) | bits.take(1)
        n += 1
        if (n, code) in table:
            return table[(n, code)]
        if n > 15:
            raise ValueError("no such Huffman code")


def dynamic_lengths(bits):
    """3.2.7: the literal/length and distance code lengths of a dynamic block."""
    hlit, hdist, hclen = bits.take(5) + 257, bits.take(5) + 1, bits.take(4) + 4
    clen = [0] * 19
    for k in range(hclen):
        clen[CLEN_ORDER[k]] = bits.take(3)
    table = canonical(clen)
    lengths = []
    while len(lengths) < hlit + hdist:
        sym = decode(bits, table)
        if sym < 16:
            lengths.append(sym)
        elif sym == 16:
            lengths += [lengths[-1]] * (3 + bits.take(2))
        elif sym == 17:
            lengths += [0] * (3 + bits.take(3))
        else:
            lengths += [0] * (11 + bits.take(7))
    return lengths[:hlit], lengths[hlit:]


def is_zero_run_table(lit, dist):
    """The compressor's own table: 255 literals of 8 bits and one of 9, one
    distance code (code 0: distance 1)."""
    lit_lengths = sorted(lit[:256])
    return lit_lengths == [8] * 255 + [9] and [k for k, n in enumerate(dist) if n] == [0]


def inflate_block(bits, lit, dist):
    """The bytes of one Huffman block (3.2.5), its matches copied."""
    lit_table, dist_table = canonical(lit), canonical(dist)
    out = bytearray()
    while True:
        sym = decode(bits, lit_table)
        if sym < 256:
            out.append(sym)
        elif sym == 256:
            return bytes(out)
        else:
            k = sym - 257
            length = LENGTH_BASE[k] + bits.take(LENGTH_EXTRA[k])
            d = decode(bits, dist_table)
            distance = DIST_BASE[d] + bits.take(DIST_EXTRA[d])
            for _ in range(length):
                out.append(out[-distance])


def raw_blocks(chunk):
    """The chunk's leading stored and zero-run blocks, in order, each as
    (kind, payload); empty stored blocks (the padding before libdeflate's
    stream) are left out. Stops at the first other block or a final one."""
    if len(chunk) < 2 or (chunk[0] & 0x0F) != 8 or ((chunk[0] << 8) | chunk[1]) % 31:
        raise ValueError("not a zlib stream")
    bits = Bits(chunk, 2)
    blocks = []
    while True:
        final, btype = bits.take(1), bits.take(2)
        if btype == 0:
            bits.align()
            n, n_complement = bits.take(16), bits.take(16)
            if n ^ n_complement != 0xFFFF:
                raise ValueError("stored block: LEN and NLEN disagree")
            start = bits.pos >> 3
            bits.pos += 8 * n
            if n:
                blocks.append(("stored", chunk[start:start + n]))
        elif btype == 2:
            lit, dist = dynamic_lengths(bits)
            if not is_zero_run_table(lit, dist):
                return blocks
            blocks.append(("zero-run", inflate_block(bits, lit, dist)))
        else:
            return blocks
        if final:
            return blocks


def shuffled(values):
    """HDF5's shuffle filter by its definition: of n elements of s bytes
    (little-endian), byte plane b holds byte b of every element, plane 0
    first."""
    raw = values.astype(values.dtype.newbyteorder("<")).tobytes()
    size = values.dtype.itemsize
    return b"".join(raw[b::size] for b in range(size))
