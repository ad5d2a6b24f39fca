/// @file test_output.cpp
/// RunWriter / read_run_file: round trip, partial files, foreign files,
/// unwritable paths, XDMF sidecar, and (when available) h5py compatibility.

#include "indentlab/error.hpp"
#include "indentlab/output.hpp"
#include "indentlab/xml.hpp"
#include "support/scratch_dir.hpp"
#include "support/stored_chunk.hpp"

#include <gtest/gtest.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include <hdf5.h>
namespace {
hid_t test_h5_default() {
  return H5P_DEFAULT;
}
hid_t test_h5e_default() {
  return H5E_DEFAULT;
}
} // namespace
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using indentlab::IoError;
using indentlab::read_run_file;
using indentlab::RunFile;
using indentlab::RunWriter;

namespace {

constexpr int kNx = 7, kNy = 5, kSteps = 10, kSnaps = 2;
const char* const kScene = R"({"grid":{"dx":0.5,"nx":7},"material":{"kappa":1.7}})";

/// A fresh directory per test, removed at the end unless the test failed.
class OutputTest : public ::testing::Test {
protected:
  void SetUp() override { dir_ = std::make_unique<indentlab::testing::ScratchDir>("indentlab_output"); }
  void TearDown() override { dir_.reset(); }
  std::string file(const std::string& name) const { return (*dir_ / name).string(); }

  std::unique_ptr<indentlab::testing::ScratchDir> dir_;
};

std::vector<double> grid_x() {
  std::vector<double> x(kNx);
  for (int i = 0; i < kNx; ++i)
    x[i] = 0.5 * i;
  return x;
}
std::vector<double> grid_y() {
  std::vector<double> y(kNy);
  for (int j = 0; j < kNy; ++j)
    y[j] = 0.25 * j;
  return y;
}

/// Deterministic, non-trivial values (not exactly representable in decimal).
double value(int step, int kind, int i) {
  return (step + 1) * 0.1 + kind / 3.0 + i * 1e-3;
}
float fvalue(int snap, int field, int k) {
  return static_cast<float>(snap * 1.1 + field * 0.7 + k / 7.0);
}

std::vector<double> row(int step, int kind) {
  std::vector<double> r(kNx);
  for (int i = 0; i < kNx; ++i)
    r[i] = value(step, kind, i);
  return r;
}

const std::vector<std::string> kFields = {"sigma_xx", "sigma_yy", "v"};

std::vector<float> snap_field(int snap, int field) {
  std::vector<float> f(kNx * kNy);
  for (int k = 0; k < kNx * kNy; ++k)
    f[k] = fvalue(snap, field, k);
  return f;
}

void write_steps(RunWriter& w, int from, int to) {
  for (int s = from; s < to; ++s)
    w.append_step(value(s, 0, 0), value(s, 1, 0), value(s, 2, 0), value(s, 3, 0), value(s, 4, 0), row(s, 5),
                  row(s, 6), row(s, 7));
}

void write_snapshot(RunWriter& w, int snap) {
  std::vector<std::vector<float>> data;
  for (std::size_t f = 0; f < kFields.size(); ++f)
    data.push_back(snap_field(snap, int(f)));
  std::vector<std::pair<std::string, const std::vector<float>*>> fields;
  for (std::size_t f = 0; f < kFields.size(); ++f)
    fields.emplace_back(kFields[f], &data[f]);
  w.append_snapshot(0.5 + snap, fields);
}

/// Writes the standard small run (10 steps, 2 snapshots), without finish().
void write_run(RunWriter& w) {
  write_steps(w, 0, 5);
  write_snapshot(w, 0);
  w.flush(5);
  write_steps(w, 5, kSteps);
  write_snapshot(w, 1);
  w.flush(kSteps);
}

std::vector<std::pair<std::string, double>> flat() {
  return {{"material.kappa", 1.7}, {"grid.dx", 0.5}, {"grid.nx", 7.0}};
}

void expect_steps(const RunFile& r, int n) {
  ASSERT_EQ(r.t.size(), std::size_t(n));
  ASSERT_EQ(r.X.size(), std::size_t(n));
  ASSERT_EQ(r.X_subgrid.size(), std::size_t(n));
  ASSERT_EQ(r.P.size(), std::size_t(n));
  ASSERT_EQ(r.p.size(), std::size_t(n));
  ASSERT_EQ(r.nx, kNx);
  ASSERT_EQ(r.sigma_yy.size(), std::size_t(n * kNx));
  ASSERT_EQ(r.v.size(), std::size_t(n * kNx));
  ASSERT_EQ(r.u.size(), std::size_t(n * kNx));
  for (int s = 0; s < n; ++s) {
    EXPECT_EQ(r.t[s], value(s, 0, 0));
    EXPECT_EQ(r.X[s], value(s, 1, 0));
    EXPECT_EQ(r.X_subgrid[s], value(s, 2, 0));
    EXPECT_EQ(r.P[s], value(s, 3, 0));
    EXPECT_EQ(r.p[s], value(s, 4, 0));
    for (int i = 0; i < kNx; ++i) {
      EXPECT_EQ(r.sigma_yy[s * kNx + i], value(s, 5, i));
      EXPECT_EQ(r.v[s * kNx + i], value(s, 6, i));
      EXPECT_EQ(r.u[s * kNx + i], value(s, 7, i));
    }
  }
}

void expect_snapshots(const RunFile& r, const std::string& path, int m) {
  ASSERT_EQ(r.snapshot_t.size(), std::size_t(m));
  ASSERT_EQ(r.snapshot_fields, kFields); // creation order is kept
  for (int k = 0; k < m; ++k) {
    EXPECT_EQ(r.snapshot_t[k], 0.5 + k);
    for (std::size_t f = 0; f < kFields.size(); ++f)
      EXPECT_EQ(r.read_snapshot(path, kFields[f], k), snap_field(k, int(f)))
          << kFields[f] << " snapshot " << k;
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

template <class F> std::string io_error_message(F&& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "no exception";
}

/// A python3 that has h5py, or "" (the PATH one may be a pyenv without it).
std::string python_with_h5py() {
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    const std::string cmd = std::string(py) + " -c 'import h5py' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

} // namespace

TEST_F(OutputTest, RoundTripIsExact) {
  const std::string path = file("run.h5");
  {
    RunWriter w(path, kScene, flat(), grid_x(), grid_y());
    EXPECT_EQ(w.final_path(), path);
    EXPECT_EQ(w.partial_path(), path + ".partial");
    write_run(w);
    EXPECT_TRUE(fs::exists(path + ".partial"));
    EXPECT_FALSE(fs::exists(path));
    w.finish(R"({"status":"complete","P_max":3.25,"converged":true,"list":[1,2]})", true, kSteps);
    EXPECT_FALSE(fs::exists(path + ".partial"));
    EXPECT_TRUE(fs::exists(path));
  }
  const RunFile r = read_run_file(path);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.steps_done, kSteps);
  EXPECT_EQ(r.scene_json, kScene);
  EXPECT_EQ(r.summary_json, R"({"status":"complete","P_max":3.25,"converged":true,"list":[1,2]})");
  EXPECT_EQ(r.x, grid_x());
  EXPECT_EQ(r.y, grid_y());
  expect_steps(r, kSteps);
  expect_snapshots(r, path, kSnaps);

  EXPECT_NE(io_error_message([&] { (void)r.read_snapshot(path, "nope", 0); }).find("nope"),
            std::string::npos);
  EXPECT_NE(io_error_message([&] { (void)r.read_snapshot(path, "v", 2); }).find("out of range"),
            std::string::npos);
}

TEST_F(OutputTest, RootAttributesWithRawApi) {
  const std::string path = file("attrs.h5");
  {
    RunWriter w(path, kScene, flat(), grid_x(), grid_y());
    write_run(w);
    w.finish("{}", true, kSteps);
  }
  H5Eset_auto2(test_h5e_default(), nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, test_h5_default());
  ASSERT_GE(f, 0);
  for (const char* name :
       {"format", "version", "complete", "steps_done", "scene_json", "material.kappa", "grid.dx", "grid.nx"})
    EXPECT_GT(H5Aexists(f, name), 0) << name;
  const hid_t a = H5Aopen(f, "material.kappa", test_h5_default());
  ASSERT_GE(a, 0);
  const hid_t t = H5Aget_type(a);
  EXPECT_EQ(H5Tget_class(t), H5T_FLOAT);
  EXPECT_EQ(H5Tget_size(t), 8u);
  H5Tclose(t);
  H5Aclose(a);
  H5Fclose(f);
}

TEST_F(OutputTest, DestructorWithoutFinishLeavesReadablePartial) {
  const std::string path = file("killed.h5");
  {
    RunWriter w(path, kScene, flat(), grid_x(), grid_y());
    write_steps(w, 0, 4);
    write_snapshot(w, 0);
    w.flush(4);
    write_steps(w, 4, 6); // appended but never flushed explicitly
  }
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(fs::exists(path + ".partial"));
  const RunFile r = read_run_file(path + ".partial");
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.steps_done, 4);
  EXPECT_EQ(r.scene_json, kScene);
  EXPECT_TRUE(r.summary_json.empty());
  expect_steps(r, 6); // the destructor flushed what had been appended
  expect_snapshots(r, path + ".partial", 1);
}

// The writer gathers stored steps and writes them a block at a time (a
// surface chunk's rows: 3 at nx = 2049; 1024 at most), and every flush
// writes what it holds first: a copy of the partial file's bytes taken
// right after each flush, read as a file of its own, holds every step
// given by then with its values, whether the flush came inside a block, at
// a block's end or with nothing pending, and so do the destructor's and
// finish's files.
TEST_F(OutputTest, EveryFlushPutsEveryStepGivenOnDisk) {
  constexpr int wide = 2049; // 8192 / 2049: blocks of 3 rows
  std::vector<double> x(wide), y = {0.0, 0.5};
  for (int i = 0; i < wide; ++i)
    x[i] = 0.5 * i;
  const auto surface_row = [](int step, int kind) {
    std::vector<double> r(wide);
    for (int i = 0; i < wide; ++i)
      r[i] = value(step, kind, i);
    return r;
  };
  const auto expect_given = [&](const RunFile& r, int n, const std::string& what) {
    ASSERT_EQ(r.t.size(), static_cast<std::size_t>(n)) << what;
    ASSERT_EQ(r.sigma_yy.size(), static_cast<std::size_t>(n) * wide) << what;
    for (int s = 0; s < n; ++s) {
      EXPECT_EQ(r.t[s], value(s, 0, 0)) << what << ", step " << s;
      EXPECT_EQ(r.X[s], value(s, 1, 0)) << what << ", step " << s;
      EXPECT_EQ(r.p[s], value(s, 4, 0)) << what << ", step " << s;
      for (int i : {0, 1, wide / 2, wide - 1}) {
        EXPECT_EQ(r.sigma_yy[static_cast<std::size_t>(s) * wide + i], value(s, 5, i))
            << what << ", step " << s;
        EXPECT_EQ(r.u[static_cast<std::size_t>(s) * wide + i], value(s, 7, i)) << what << ", step " << s;
      }
    }
  };
  const auto write = [&](RunWriter& w, int from, int to) {
    for (int s = from; s < to; ++s)
      w.append_step(value(s, 0, 0), value(s, 1, 0), value(s, 2, 0), value(s, 3, 0), value(s, 4, 0),
                    surface_row(s, 5), surface_row(s, 6), surface_row(s, 7));
  };
  const std::string path = file("blocks.h5");
  {
    RunWriter w(path, kScene, flat(), x, y);
    int given = 0;
    for (int to : {2, 3, 3, 10, 12, 13}) { // inside a block, at its end, nothing new, ...
      write(w, given, to);
      given = to;
      w.flush(given);
      const std::string copy = file("blocks_at_" + std::to_string(given) + ".h5");
      fs::copy_file(path + ".partial", copy, fs::copy_options::overwrite_existing);
      expect_given(read_run_file(copy), given, "flushed at " + std::to_string(given));
    }
    write(w, given, 17); // given, never flushed: the destructor's
  }
  expect_given(read_run_file(path + ".partial"), 17, "the destructor's file");
  {
    RunWriter w(path, kScene, flat(), x, y);
    write(w, 0, 5);
    w.finish("{}", true, 5);
  }
  expect_given(read_run_file(path), 5, "finished");
}

TEST_F(OutputTest, PartialFileIsReadableAfterFlushOnly) {
  const std::string path = file("flushed.h5");
  RunWriter w(path, kScene, flat(), grid_x(), grid_y());
  write_steps(w, 0, 3);
  w.flush(3);
  // HDF5 file locking forbids opening the file while the writer holds it,
  // so only check the file exists and has data on disk.
  EXPECT_TRUE(fs::exists(path + ".partial"));
  EXPECT_GT(fs::file_size(path + ".partial"), 0u);
}

TEST_F(OutputTest, IncompleteFinishStillRenames) {
  const std::string path = file("stopped.h5");
  {
    RunWriter w(path, kScene, {}, grid_x(), grid_y());
    write_steps(w, 0, 3);
    w.finish(R"({"status":"diverged"})", false, 3);
  }
  const RunFile r = read_run_file(path);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.steps_done, 3);
  expect_steps(r, 3);
  EXPECT_TRUE(r.snapshot_t.empty());
  EXPECT_TRUE(r.snapshot_fields.empty());
  EXPECT_FALSE(fs::exists(file("stopped.xdmf"))); // no snapshots, no sidecar
}

TEST_F(OutputTest, MisuseThrowsIoError) {
  const std::string path = file("misuse.h5");
  RunWriter w(path, kScene, {}, grid_x(), grid_y());
  EXPECT_THROW(w.append_step(0, 0, 0, 0, 0, std::vector<double>(3), row(0, 0), row(0, 0)), IoError);
  std::vector<float> small(3);
  EXPECT_THROW(w.append_snapshot(0.0, {{"a", &small}}), IoError);
  write_snapshot(w, 0);
  std::vector<float> ok(kNx * kNy);
  EXPECT_THROW(w.append_snapshot(1.0, {{"other", &ok}}), IoError);
  w.finish("", true, 0);
  EXPECT_THROW(w.flush(1), IoError);
  EXPECT_THROW(w.finish("", true, 0), IoError);
}

TEST_F(OutputTest, ForeignTextAndMissingFiles) {
  // HDF5 file without the format attribute, made with the raw C API.
  const std::string foreign = file("foreign.h5");
  {
    const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, test_h5_default(), test_h5_default());
    ASSERT_GE(f, 0);
    const hid_t g = H5Gcreate2(f, "data", test_h5_default(), test_h5_default(), test_h5_default());
    ASSERT_GE(g, 0);
    H5Gclose(g);
    H5Fclose(f);
  }
  EXPECT_EQ(io_error_message([&] { (void)read_run_file(foreign); }),
            "'" + foreign + "' is an HDF5 file but not an IndentLab run (no format attribute)");

  const std::string text = file("notes.txt");
  std::ofstream(text) << "this is not HDF5\n";
  EXPECT_EQ(io_error_message([&] { (void)read_run_file(text); }), "'" + text + "' is not an HDF5 file");

  const std::string missing = file("missing.h5");
  EXPECT_EQ(io_error_message([&] { (void)read_run_file(missing); }),
            "cannot open '" + missing + "': no such file");
}

TEST_F(OutputTest, UnwritablePathNamesThePath) {
  for (const std::string& path : {file("no/such/dir/run.h5"), std::string("/proc/indentlab/x.h5")}) {
    const std::string msg = io_error_message([&] { RunWriter w(path, kScene, {}, grid_x(), grid_y()); });
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    std::printf("  message: %s\n", msg.c_str());
    EXPECT_EQ(msg.find("no exception"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("wrong exception type"), std::string::npos) << msg;
  }
}

TEST_F(OutputTest, XdmfSidecar) {
  const std::string path = file("run.h5");
  {
    RunWriter w(path, kScene, flat(), grid_x(), grid_y());
    write_run(w);
    w.finish("{}", true, kSteps);
  }
  const std::string xdmf = file("run.xdmf");
  ASSERT_TRUE(fs::exists(xdmf));
  const std::string x = slurp(xdmf);
  EXPECT_EQ(x.rfind("<?xml", 0), 0u);
  EXPECT_NE(x.find("<Xdmf"), std::string::npos);
  EXPECT_NE(x.find("</Xdmf>"), std::string::npos);
  EXPECT_NE(x.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"0.5\"/>"), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"1.5\"/>"), std::string::npos);
  EXPECT_NE(x.find("3DCoRectMesh"), std::string::npos);
  EXPECT_NE(x.find("Dimensions=\"1 5 7\""), std::string::npos);
  EXPECT_NE(x.find("ItemType=\"HyperSlab\""), std::string::npos);
  EXPECT_NE(x.find(">run.h5:/snapshots/sigma_xx<"), std::string::npos);
  EXPECT_EQ(x.find(dir_->string()), std::string::npos); // relative reference only
  // Balanced elements (cheap well-formedness check).
  auto count = [&](const std::string& s) {
    std::size_t n = 0;
    for (auto p = x.find(s); p != std::string::npos; p = x.find(s, p + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(count("<Grid "), count("</Grid>"));
  EXPECT_EQ(count("<Attribute "), count("</Attribute>"));
  EXPECT_EQ(count("<Attribute "), std::size_t(kSnaps) * kFields.size());
  if (std::system("xmllint --version >/dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("xmllint --noout '" + xdmf + "'").c_str()), 0);
  }
}

TEST_F(OutputTest, LargeSceneJsonFits) {
  const std::string path = file("big.h5");
  std::string big = "{\"pad\":\"" + std::string(200000, 'x') + "\"}";
  {
    RunWriter w(path, big, flat(), grid_x(), grid_y());
    write_steps(w, 0, 1);
    w.finish("{}", true, 1);
  }
  EXPECT_EQ(read_run_file(path).scene_json, big);
}

TEST_F(OutputTest, ReadableByH5py) {
  // The C++ reading checks above are unconditional; this one needs h5py.
  const std::string path = file("run.h5");
  {
    RunWriter w(path, kScene, flat(), grid_x(), grid_y());
    write_run(w);
    w.finish(R"({"status":"complete"})", true, kSteps);
  }
  const std::string py = python_with_h5py();
  if (py.empty()) GTEST_SKIP() << "python3 with h5py not available";
  const std::string script =
      "import h5py, sys\n"
      "f = h5py.File(sys.argv[1], 'r')\n"
      "a = f.attrs\n"
      "fmt = a['format']\n"
      "fmt = fmt.decode() if isinstance(fmt, bytes) else str(fmt)\n"
      "assert fmt == 'indentlab-run', fmt\n"
      "assert int(a['version']) == 1 and int(a['complete']) == 1\n"
      "assert int(a['steps_done']) == 10\n"
      "assert abs(float(a['material.kappa']) - 1.7) == 0\n"
      "assert 'kappa' in (a['scene_json'].decode() if isinstance(a['scene_json'], bytes) "
      "else str(a['scene_json']))\n"
      "assert f['grid/x'].shape == (7,) and f['grid/y'].shape == (5,)\n"
      "for k in ('t', 'X', 'X_subgrid', 'P', 'p'): assert f['series/' + k].shape == (10,), k\n"
      "for k in ('sigma_yy', 'v', 'u'): assert f['surface/' + k].shape == (10, 7), k\n"
      "assert f['snapshots/t'].shape == (2,)\n"
      "for k in ('sigma_xx', 'sigma_yy', 'v'):\n"
      "    d = f['snapshots/' + k]\n"
      "    assert d.shape == (2, 5, 7) and d.dtype == 'float32', (k, d.shape, d.dtype)\n"
      "assert f['summary'].attrs['status'] in (b'complete', 'complete')\n"
      "assert f['series/t'][3] == 0.4 + 0.0\n";
  const std::string script_path = file("check.py");
  std::ofstream(script_path) << script;
  const std::string cmd = py + " '" + script_path + "' '" + path + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// Snapshots compressed away from the writer (compress_snapshot, written by
// H5Dwrite_chunk) against HDF5's own filter pipeline (the same values given
// to append_snapshot as they are): both datasets carry the filters shuffle
// then deflate, the stored chunks are compressed with both applied, and
// HDF5's reading (which undoes the filters itself) gives back the
// in-memory floats bit for bit from either file.
namespace {

/// A field like a snapshot's: zero beyond an active region, smooth values
/// with a full mantissa inside, a denormal, a negative zero; nx * ny odd.
constexpr int kBigNx = 61, kBigNy = 37;
std::vector<float> field_like(int seed) {
  std::vector<float> f(kBigNx * kBigNy, 0.0f);
  for (int j = 0; j < kBigNy; ++j)
    for (int i = 0; i < kBigNx; ++i)
      if (i * i + j * j < 30 * 30)
        f[j * kBigNx + i] = static_cast<float>(std::sin(0.37 * i + 0.11 * j * seed) / (1.0 + i + j) * 1e-3);
  f[5] = 1e-42f; // denormal
  f[6] = -0.0f;
  return f;
}

std::vector<double> big_axis(int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i)
    v[i] = 0.01 * i;
  return v;
}

/// The filters of snapshots/<field>, in pipeline order.
std::vector<H5Z_filter_t> filters_of(const std::string& path, const std::string& field) {
  std::vector<H5Z_filter_t> out;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, test_h5_default());
  const hid_t d = H5Dopen2(f, ("snapshots/" + field).c_str(), test_h5_default());
  const hid_t dcpl = H5Dget_create_plist(d);
  const int n = H5Pget_nfilters(dcpl);
  for (int i = 0; i < n; ++i) {
    unsigned flags = 0, cd[8] = {};
    std::size_t ncd = 8;
    char name[64] = {};
    unsigned config = 0;
    out.push_back(
        H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &ncd, cd, sizeof name, name, &config));
  }
  H5Pclose(dcpl);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

} // namespace

TEST_F(OutputTest, PrecompressedSnapshotsReadBackThroughHdf5sFilters) {
  const std::vector<std::string> names = {"u", "sigma_yy"};
  const std::string piped = file("piped.h5"), direct = file("direct.h5");
  for (const std::string& path : {piped, direct}) {
    RunWriter w(path, kScene, flat(), big_axis(kBigNx), big_axis(kBigNy));
    for (int k = 0; k < 3; ++k) {
      std::vector<std::vector<float>> values = {field_like(k), field_like(k + 5)};
      if (path == piped) {
        w.append_snapshot(0.1 * k, {{names[0], &values[0]}, {names[1], &values[1]}});
      } else {
        w.append_snapshot(indentlab::compress_snapshot(0.1 * k, names, values));
      }
      w.flush(k);
    }
    w.finish("{}", true, 3);
  }
  for (const std::string& name : names) {
    EXPECT_EQ(filters_of(direct, name), (std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE}));
    EXPECT_EQ(filters_of(piped, name), filters_of(direct, name));
  }
  for (const std::string& path : {piped, direct}) {
    SCOPED_TRACE(path);
    const RunFile r = read_run_file(path);
    ASSERT_EQ(r.snapshot_t.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(r.snapshot_t[k], 0.1 * k);
      for (std::size_t f = 0; f < names.size(); ++f) {
        std::uint32_t mask = 99;
        const auto stored = indentlab::testing::stored_chunk(path, names[f], k, mask);
        ASSERT_FALSE(stored.empty());
        EXPECT_LT(stored.size(), 4u * kBigNx * kBigNy) << "the chunk is compressed";
        EXPECT_EQ(mask, 0u) << "both filters applied";
        // HDF5 undoes the filters: the floats given, bit for bit (-0, denormal).
        const std::vector<float> back = r.read_snapshot(path, names[f], k);
        const std::vector<float> given = field_like(f == 0 ? k : k + 5);
        ASSERT_EQ(back.size(), given.size());
        EXPECT_EQ(std::memcmp(back.data(), given.data(), 4 * given.size()), 0) << names[f] << " " << k;
      }
    }
  }
}

// After the first snapshot a snapshot may give its fields in another order
// (the names say which is which): each field goes under its own name,
// written through HDF5's filters or as compressed chunks alike.
TEST_F(OutputTest, SnapshotFieldsInAnotherOrderGoUnderTheirNames) {
  const std::vector<std::vector<std::string>> order = {{"u", "sigma_yy", "v"}, {"v", "u", "sigma_yy"}};
  const std::vector<std::string> declared = order[0];
  // A field of its own for each name and snapshot: field_like(seed(name, k)).
  const auto seed = [&](const std::string& name, int k) {
    return 1 + 3 * k + static_cast<int>(std::find(declared.begin(), declared.end(), name) - declared.begin());
  };
  const std::string piped = file("order_piped.h5"), direct = file("order_direct.h5");
  for (const std::string& path : {piped, direct}) {
    RunWriter w(path, kScene, flat(), big_axis(kBigNx), big_axis(kBigNy));
    for (int k = 0; k < 2; ++k) {
      const std::vector<std::string>& names = order[k];
      std::vector<std::vector<float>> values;
      for (const std::string& name : names)
        values.push_back(field_like(seed(name, k)));
      if (path == piped) {
        std::vector<std::pair<std::string, const std::vector<float>*>> named;
        for (std::size_t f = 0; f < names.size(); ++f)
          named.emplace_back(names[f], &values[f]);
        w.append_snapshot(0.1 * k, named);
      } else {
        w.append_snapshot(indentlab::compress_snapshot(0.1 * k, names, values));
      }
    }
    w.finish("{}", true, 2);
  }
  for (const std::string& path : {piped, direct}) {
    SCOPED_TRACE(path);
    const RunFile r = read_run_file(path);
    ASSERT_EQ(r.snapshot_t.size(), 2u);
    for (int k = 0; k < 2; ++k)
      for (const std::string& name : declared) {
        const std::vector<float> back = r.read_snapshot(path, name, k), given = field_like(seed(name, k));
        ASSERT_EQ(back.size(), given.size());
        EXPECT_EQ(std::memcmp(back.data(), given.data(), 4 * given.size()), 0)
            << name << " of snapshot " << k;
      }
  }
}

TEST_F(OutputTest, PrecompressedSnapshotsReadBackBitIdenticalThroughH5py) {
  const std::string path = file("direct.h5");
  {
    RunWriter w(path, kScene, flat(), big_axis(kBigNx), big_axis(kBigNy));
    w.append_snapshot(indentlab::compress_snapshot(0.25, {"v"}, {field_like(3)}));
    w.finish("{}", true, 1);
  }
  const std::string py = python_with_h5py();
  if (py.empty()) GTEST_SKIP() << "python3 with h5py not available";
  const std::string raw = file("v.f32");
  {
    const std::vector<float> v = field_like(3);
    std::ofstream out(raw, std::ios::binary);
    out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(4 * v.size()));
  }
  const std::string script = "import h5py, numpy, sys\n"
                             "f = h5py.File(sys.argv[1], 'r')\n"
                             "d = f['snapshots/v']\n"
                             "assert d.shape == (1, 37, 61) and d.dtype == 'float32', d.shape\n"
                             "assert d.compression == 'gzip' and d.compression_opts == 1 and d.shuffle\n"
                             "want = numpy.fromfile(sys.argv[2], dtype='<u4').reshape(37, 61)\n"
                             "got = d[0].view('<u4')\n"
                             "assert (got == want).all(), int((got != want).sum())\n"
                             "assert f['snapshots/t'][0] == 0.25\n";
  const std::string script_path = file("check.py");
  std::ofstream(script_path) << script;
  const std::string cmd = py + " '" + script_path + "' '" + path + "' '" + raw + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// XML 1.0 (section 2.4, 2.2): the five markup characters as entities, the
// control characters below 0x20 other than tab and newline dropped, UTF-8 kept.
TEST(XmlEscape, MarkupCharactersBecomeEntitiesAndControlCharactersAreDropped) {
  EXPECT_EQ(indentlab::xml_escape(R"(a<b>&"c"'d')"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
  EXPECT_EQ(indentlab::xml_escape(std::string("x\x01y\tz\n\x1f", 7)), "xy\tz\n");
  EXPECT_EQ(indentlab::xml_escape("σ_yy θ"), "σ_yy θ");
  EXPECT_EQ(indentlab::xml_escape(""), "");
}
