#pragma once
/// @file snapshot_read_back.hpp
/// Checks shared by the tests of the snapshots' chunks (test_stored_planes,
/// test_zero_run_planes): the same field gives the same chunk whichever
/// compressor makes it, and h5py, a reader that is not ours, reads back a
/// run file's snapshot bit for bit.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "indentlab/snapshot_codec.hpp"

namespace indentlab::testing {

/// Each field twice over: a compressor kept between the fields and a fresh
/// one give the same chunk.
inline void expect_same_chunk_from_fresh_and_kept_compressors(const std::vector<std::vector<float>>& fields) {
  FieldCompressor kept;
  for (int round = 0; round < 2; ++round)
    for (std::size_t k = 0; k < fields.size(); ++k) {
      FieldCompressor fresh;
      EXPECT_TRUE(kept.compress(fields[k]) == fresh.compress(fields[k]))
          << "field " << k << ", round " << round;
    }
}

/// h5py (Debian's /usr/bin/python3) opens snapshots/u of the run file at
/// `path` (nx x ny), finds it shuffled and deflated, and reads snapshot 1
/// as the floats `u1`, bit for bit. Skips the test where h5py is missing.
/// Writes its files into `dir`.
inline void expect_h5py_reads_snapshot_1_of_u(const std::filesystem::path& dir, const std::string& path,
                                              const std::vector<float>& u1, int nx, int ny) {
  std::ofstream((dir / "u1.f32").string(), std::ios::binary)
      .write(reinterpret_cast<const char*>(u1.data()), static_cast<std::streamsize>(4 * u1.size()));
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with h5py not available";
  const std::string script = "import h5py, numpy, sys\n"
                             "d = h5py.File(sys.argv[1], 'r')['snapshots/u']\n"
                             "assert d.compression == 'gzip' and d.shuffle\n"
                             "want = numpy.fromfile(sys.argv[2], dtype='<u4').reshape(" +
                             std::to_string(ny) + ", " + std::to_string(nx) +
                             ")\n"
                             "got = d[1].view('<u4')\n"
                             "assert (got == want).all(), int((got != want).sum())\n";
  const std::string script_path = (dir / "check.py").string();
  std::ofstream(script_path) << script;
  const std::string cmd =
      "/usr/bin/python3 '" + script_path + "' '" + path + "' '" + (dir / "u1.f32").string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

} // namespace indentlab::testing
