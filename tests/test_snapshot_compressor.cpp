/// @file test_snapshot_compressor.cpp
/// SnapshotCompressor (the recorder's compressor threads) against HDF5's own
/// filter pipeline: snapshots compressed on the workers and written as
/// chunks (RunWriter::append_snapshot of the CompressedSnapshot, through
/// H5Dwrite_chunk) must read back through HDF5's shuffle and deflate
/// filters as the floats given, bit for bit, and be the bytes one
/// FieldCompressor makes of each field alone, whichever worker made them.
/// Also: the fields of one snapshot are compressed side by side, a field
/// whose compression throws reaches the caller once and costs only that
/// snapshot, and workers made at idle priority compress at it (as the
/// kernel reports their policy) into the same bytes.

#include "indentlab/output.hpp"
#include "indentlab/run_writer.hpp"
#include "indentlab/snapshot_codec.hpp"
#include "snapshot_compressor.hpp"
#include "support/stored_chunk.hpp"

#include <gtest/gtest.h>

#include "support/chunk_reference.hpp"
#include "support/scratch_dir.hpp"
#include "support/thread_policies.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <new>
#include <optional>
#include <sched.h>
#include <string>
#include <tuple>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using indentlab::CompressedSnapshot;
using indentlab::FieldCompressor;
using indentlab::RunWriter;
using indentlab::SnapshotCompressor;

namespace {

using indentlab::testing::axis;

fs::path fresh_dir(const std::string& name) {
  return indentlab::testing::fresh_scratch_dir_for_test("indentlab_compressor_" + name);
}

/// Field f of snapshot s on an nx x ny grid, of one of three kinds: a
/// wave front (zero beyond a quarter circle, smooth inside, a denormal and
/// a negative zero), noise of full mantissas (next to incompressible:
/// deflate's stored blocks), and mostly zero with a few spikes. Element 0
/// holds s + f / 100, so that a codec can tell which field it is given.
std::vector<float> field(int nx, int ny, int s, int f) {
  std::vector<float> v(static_cast<std::size_t>(nx) * ny, 0.0f);
  std::uint32_t lcg = 12345u + 977u * static_cast<std::uint32_t>(s * 31 + f);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      float& x = v[static_cast<std::size_t>(j) * nx + i];
      if (f % 3 == 0 && i * i + j * j < (nx * nx + ny * ny) / 4)
        x = static_cast<float>(std::sin(0.37 * i + 0.11 * j * (s + 1)) / (1.0 + i + j) * 1e-3);
      else if (f % 3 == 1) {
        lcg = lcg * 1664525u + 1013904223u;
        x = static_cast<float>(lcg) * 1e-9f - 2.0f;
      } else if (f % 3 == 2 && (i * 7 + j * 3) % 97 == 0)
        x = 1.0f + static_cast<float>(i);
    }
  if (v.size() > 6) {
    v[5] = 1e-42f;
    v[6] = -0.0f;
  }
  v[0] = static_cast<float>(s) + 0.01f * static_cast<float>(f);
  return v;
}

std::vector<std::string> names_of(int fields) {
  std::vector<std::string> n;
  for (int f = 0; f < fields; ++f)
    n.push_back(std::string(1, 'f').append(std::to_string(f)));
  return n;
}

std::vector<std::vector<float>> snapshot(int nx, int ny, int s, int fields) {
  std::vector<std::vector<float>> v;
  for (int f = 0; f < fields; ++f)
    v.push_back(field(nx, ny, s, f));
  return v;
}

/// Every stored chunk of `direct` made with both of its dataset's filters
/// (mask 0), the bytes one FieldCompressor makes of that field alone, and
/// HDF5's reading of it (its own deflate and shuffle filters, inflating
/// with zlib) the floats given, bit for bit.
void expect_chunks_read_back(const std::string& direct, int nx, int ny, int fields,
                             const std::vector<int>& which) {
  const indentlab::RunFile r = indentlab::read_run_file(direct);
  ASSERT_EQ(r.snapshot_t.size(), which.size());
  const std::vector<std::string> names = names_of(fields);
  for (std::size_t k = 0; k < which.size(); ++k) {
    EXPECT_EQ(r.snapshot_t[k], 0.1 * which[k]);
    for (int f = 0; f < fields; ++f) {
      std::uint32_t mask = 99;
      const auto stored = indentlab::testing::stored_chunk(direct, names[f], static_cast<int>(k), mask);
      ASSERT_FALSE(stored.empty()) << names[f] << " " << k;
      EXPECT_EQ(mask, 0u);
      const std::vector<float> given = field(nx, ny, which[k], f);
      FieldCompressor alone;
      EXPECT_TRUE(stored == alone.compress(given))
          << nx << " x " << ny << ", field " << f << " of snapshot " << which[k] << ": " << stored.size()
          << " bytes from the workers, not those of one FieldCompressor";
      const std::vector<float> back = r.read_snapshot(direct, names[f], static_cast<int>(k));
      ASSERT_EQ(back.size(), given.size());
      EXPECT_EQ(std::memcmp(back.data(), given.data(), 4 * given.size()), 0) << names[f] << " " << k;
    }
  }
}

} // namespace

// Snapshots handed over one at a time as the recorder does (the one before
// taken and written just before the next is submitted), on grids from one
// node to one of several deflate blocks a field, 1 to 7 fields, 1 to 8
// workers (more workers than fields included).
TEST(SnapshotCompressor, ParallelFieldsAreChunksHdf5sFiltersReadBack) {
  struct Case {
    int nx, ny, fields;
    std::size_t threads;
  };
  const fs::path dir = fresh_dir("chunks");
  for (const Case c : {Case{1, 1, 3, 2}, Case{5, 3, 1, 4}, Case{61, 37, 5, 3}, Case{257, 131, 7, 3},
                       Case{101, 1, 2, 8}, Case{61, 37, 4, 1}}) {
    const std::string tag = std::to_string(c.nx) + "x" + std::to_string(c.ny) + "_" +
                            std::to_string(c.fields) + "_" + std::to_string(c.threads);
    const std::string direct = (dir / (tag + "_direct.h5")).string();
    const std::vector<int> which = {0, 1, 2, 3};
    {
      RunWriter w(direct, "{}", {}, axis(c.nx), axis(c.ny));
      SnapshotCompressor compressor(c.threads);
      ASSERT_GE(compressor.threads(), 1u);
      for (int s : which) {
        if (std::optional<CompressedSnapshot> done = compressor.take()) w.append_snapshot(*done);
        compressor.submit(0.1 * s, names_of(c.fields), snapshot(c.nx, c.ny, s, c.fields));
      }
      std::optional<CompressedSnapshot> last = compressor.take();
      ASSERT_TRUE(last.has_value());
      w.append_snapshot(*last);
      EXPECT_FALSE(compressor.take().has_value()) << "nothing pending";
      w.finish("{}", true, 0);
    }
    SCOPED_TRACE(tag);
    expect_chunks_read_back(direct, c.nx, c.ny, c.fields, which);
  }
}

// Three workers, three fields: each field's codec waits until all three
// are being compressed at once, so the snapshot completes only if its
// fields are compressed side by side (a wait for that condition, with a
// bound that only a serial compressor reaches). The chunks are those one
// FieldCompressor makes alone, field after field.
TEST(SnapshotCompressor, FieldsOfASnapshotAreCompressedSideBySide) {
  std::mutex m;
  std::condition_variable cv;
  int busy = 0, most = 0;
  const SnapshotCompressor::FieldCodec codec = [&](FieldCompressor& c, const std::vector<float>& v) {
    {
      std::unique_lock lock(m);
      most = std::max(most, ++busy);
      cv.notify_all();
      cv.wait_for(lock, std::chrono::seconds(60), [&] { return most >= 3; });
    }
    std::vector<unsigned char> chunk = c.compress(v);
    std::lock_guard lock(m);
    --busy;
    return chunk;
  };
  SnapshotCompressor compressor(3, codec);
  ASSERT_EQ(compressor.threads(), 3u);
  compressor.submit(0.5, names_of(3), snapshot(257, 131, 2, 3));
  const std::optional<CompressedSnapshot> done = compressor.take();
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(most, 3) << "the three fields were never compressed at once";
  FieldCompressor alone;
  ASSERT_EQ(done->chunks.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    EXPECT_TRUE(done->chunks[f] == alone.compress(field(257, 131, 2, f))) << "field " << f;
    EXPECT_TRUE(done->values[f] == field(257, 131, 2, f)) << "field " << f << " given back as it was";
  }
  EXPECT_EQ(done->names, names_of(3));
  EXPECT_EQ(done->t, 0.5);
}

// Field 1 of snapshot 2 runs out of memory, and in snapshot 3 fields 0 and
// 2 both do: each failure reaches take() once, as std::bad_alloc, and costs
// that snapshot only; the compressor goes on, and the file keeps every
// snapshot written before and after, read back by HDF5's filters.
TEST(SnapshotCompressor, AFieldsFailureReachesTheCallerOnceAndCostsThatSnapshotOnly) {
  const int nx = 61, ny = 37, fields = 3;
  const SnapshotCompressor::FieldCodec codec = [](FieldCompressor& c, const std::vector<float>& v) {
    const float id = v[0]; // s + f / 100 (field())
    if (id == field(1, 1, 2, 1)[0] || id == field(1, 1, 3, 0)[0] || id == field(1, 1, 3, 2)[0])
      throw std::bad_alloc();
    return c.compress(v);
  };
  const fs::path dir = fresh_dir("failure");
  const std::string direct = (dir / "direct.h5").string();
  const std::vector<int> kept = {0, 1, 4, 5};
  int failures = 0;
  {
    RunWriter w(direct, "{}", {}, axis(nx), axis(ny));
    SnapshotCompressor compressor(3, codec);
    for (int s = 0; s < 6; ++s) {
      try {
        if (std::optional<CompressedSnapshot> done = compressor.take()) w.append_snapshot(*done);
      } catch (const std::bad_alloc&) {
        ++failures;
        EXPECT_FALSE(compressor.take().has_value()) << "the failed snapshot is not pending any more";
      }
      compressor.submit(0.1 * s, names_of(fields), snapshot(nx, ny, s, fields));
    }
    std::optional<CompressedSnapshot> last = compressor.take();
    ASSERT_TRUE(last.has_value());
    w.append_snapshot(*last);
    w.finish("{}", false, 0);
  }
  EXPECT_EQ(failures, 2) << "snapshots 2 and 3, once each";
  expect_chunks_read_back(direct, nx, ny, fields, kept);
}

// A FieldCompressor keeps its buffers from one field to the next (grown for
// a large field, then used for smaller ones, then grown again for a large
// incompressible one): each chunk is the one a fresh FieldCompressor makes
// of that field alone (which the tests above check against HDF5's
// filters), and what it keeps stays within held_bytes' bound.
TEST(SnapshotCompressor, AKeptFieldCompressorMakesTheChunksOfAFreshOne) {
  FieldCompressor kept;
  double largest_field = 0, largest_chunk = 0;
  for (const auto& [nx, ny, f] : {std::tuple{257, 131, 0}, std::tuple{1, 1, 0}, std::tuple{61, 37, 2},
                                  std::tuple{257, 131, 1}, std::tuple{3, 2, 1}}) {
    const std::vector<float> v = field(nx, ny, 0, f);
    FieldCompressor fresh;
    const std::vector<unsigned char> chunk = kept.compress(v);
    EXPECT_TRUE(chunk == fresh.compress(v)) << nx << " x " << ny << ", kind " << f;
    // What it keeps (held_bytes' bound): the shuffle buffer, and room for
    // the deflate stream of the largest field, at least the largest chunk
    // and within 1 % of the field and a few bytes (libdeflate's bound: the
    // field, 5 bytes a block of at least 5000 bytes, a header and padding).
    largest_field = std::max(largest_field, 4.0 * static_cast<double>(v.size()));
    largest_chunk = std::max(largest_chunk, static_cast<double>(chunk.size()));
    const double output = static_cast<double>(kept.held_bytes()) - largest_field;
    EXPECT_GE(output, largest_chunk) << nx << " x " << ny;
    EXPECT_LE(output, 1.01 * largest_field + 64) << nx << " x " << ny;
  }
  EXPECT_GT(largest_chunk, largest_field / 2) << "the noise field is next to incompressible";
}

// Of three fields on two workers, field 1 fails at once and field 0 goes on
// compressing until the caller is inside take(), which must wait for it:
// a take() that returned as soon as an error was recorded would leave
// field 0's worker writing its chunk and its count into the job after it,
// costing (or corrupting) the next snapshot too. The next snapshot is then
// the chunks a FieldCompressor makes of it alone.
TEST(SnapshotCompressor, AFailedSnapshotIsTakenOnlyOnceEveryFieldIsDone) {
  std::mutex m;
  std::condition_variable cv;
  bool error_recorded = false, taking = false, field0_done = false;
  const SnapshotCompressor::FieldCodec codec = [&](FieldCompressor& c, const std::vector<float>& v) {
    const float id = v[0]; // s + f / 100 (field())
    if (id == field(1, 1, 0, 1)[0]) throw std::bad_alloc();
    if (id == field(1, 1, 0, 2)[0]) {
      // Field 2 goes to the worker that failed field 1, once it has
      // recorded that failure (under the compressor's lock).
      std::lock_guard lock(m);
      error_recorded = true;
      cv.notify_all();
    }
    if (id == field(1, 1, 0, 0)[0]) {
      std::unique_lock lock(m);
      cv.wait_for(lock, std::chrono::seconds(60), [&] { return taking; });
    }
    std::vector<unsigned char> chunk = c.compress(v);
    if (id == field(1, 1, 0, 0)[0]) {
      std::lock_guard lock(m);
      field0_done = true;
    }
    return chunk;
  };
  SnapshotCompressor compressor(2, codec);
  ASSERT_EQ(compressor.threads(), 2u);
  // Field 0 large (a few milliseconds of deflate after the caller enters
  // take()), fields 1 and 2 small.
  std::vector<std::vector<float>> first = {field(401, 401, 0, 1), field(5, 3, 0, 1), field(5, 3, 0, 2)};
  first[0][0] = field(1, 1, 0, 0)[0];
  compressor.submit(0.0, names_of(3), first);
  {
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(60), [&] { return error_recorded; }));
    taking = true;
    cv.notify_all();
  }
  EXPECT_THROW(compressor.take(), std::bad_alloc);
  bool done_before_take_returned = false;
  {
    std::lock_guard lock(m);
    done_before_take_returned = field0_done;
  }
  ASSERT_TRUE(done_before_take_returned) << "take() returned while field 0 was still being compressed";
  compressor.submit(0.1, names_of(3), snapshot(61, 37, 1, 3));
  const std::optional<CompressedSnapshot> next = compressor.take();
  ASSERT_TRUE(next.has_value());
  ASSERT_EQ(next->chunks.size(), 3u);
  FieldCompressor alone;
  for (int f = 0; f < 3; ++f)
    EXPECT_TRUE(next->chunks[f] == alone.compress(field(61, 37, 1, f))) << "field " << f;
  EXPECT_EQ(next->t, 0.1);
}

// Workers made at idle priority: every field is compressed on a thread the
// kernel reports as SCHED_IDLE (its /proc stat, read in the codec, on the
// thread that compresses), the workers named as the compressor says; the
// chunks are the bytes one FieldCompressor makes of each field alone. Made
// at normal priority, the same codec sees the test's own policy.
TEST(SnapshotCompressor, IdleWorkersCompressAtIdlePriorityIntoTheSameBytes) {
  const int mine = indentlab::testing::policy_of_this_thread();
  ASSERT_NE(mine, SCHED_IDLE) << "the test itself runs at normal priority";
  for (const auto priority : {SnapshotCompressor::Priority::Idle, SnapshotCompressor::Priority::Normal}) {
    const bool idle = priority == SnapshotCompressor::Priority::Idle;
    SCOPED_TRACE(idle ? "idle" : "normal");
    std::mutex m;
    std::vector<int> policies;
    const SnapshotCompressor::FieldCodec codec = [&](FieldCompressor& c, const std::vector<float>& v) {
      const int policy = indentlab::testing::policy_of_this_thread();
      std::lock_guard lock(m);
      policies.push_back(policy);
      return c.compress(v);
    };
    SnapshotCompressor compressor(3, codec, priority);
    ASSERT_EQ(compressor.threads(), 3u);
    const std::vector<int> named = indentlab::testing::wait_for_threads_named(SnapshotCompressor::kThreadName,
                                                                              idle ? SCHED_IDLE : mine, 3);
    EXPECT_EQ(named.size(), 3u) << "threads named " << SnapshotCompressor::kThreadName;
    for (int p : named)
      EXPECT_EQ(p, idle ? SCHED_IDLE : mine);
    FieldCompressor alone;
    for (int s = 0; s < 4; ++s) {
      compressor.submit(0.1 * s, names_of(5), snapshot(61, 37, s, 5));
      const std::optional<CompressedSnapshot> done = compressor.take();
      ASSERT_TRUE(done.has_value());
      ASSERT_EQ(done->chunks.size(), 5u);
      for (int f = 0; f < 5; ++f)
        EXPECT_TRUE(done->chunks[f] == alone.compress(field(61, 37, s, f)))
            << "snapshot " << s << " field " << f;
    }
    ASSERT_EQ(policies.size(), 20u);
    for (int p : policies)
      EXPECT_EQ(p, idle ? SCHED_IDLE : mine) << "the policy a field was compressed at";
  }
}
