// Data safety of the run file: a run that diverges
// reports RunError with the step and the cell and keeps a readable file
// without NaN; corrupt and foreign HDF5 files give a clear IoError. The
// signal tests with a child process are in test_signals.cpp (slow).

#include <gtest/gtest.h>

// The HDF5 C macros (H5P_DEFAULT, H5T_NATIVE_*) expand to C casts.
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "child.hpp"
#include "indentlab/error.hpp"
#include "indentlab/output.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/testing/simulation_access.hpp"

using namespace reliability;
using namespace indentlab;

namespace {

/// Every stored number of a run file is finite and the steps are consistent:
/// t strictly increasing, one row per stored step, steps_done rows at least
/// (a killed run may hold rows appended after its last flush).
void expect_consistent(const RunFile& f, double dt, int surface_every = 1) {
  const std::size_t n = f.t.size();
  ASSERT_EQ(f.X.size(), n);
  ASSERT_EQ(f.P.size(), n);
  ASSERT_EQ(f.sigma_yy.size(), n * static_cast<std::size_t>(f.nx));
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(f.t[k], static_cast<double>((k + 1) * surface_every) * dt, 1e-9 * (1 + f.t[k]))
        << "row " << k;
    ASSERT_TRUE(std::isfinite(f.X[k]) && std::isfinite(f.X_subgrid[k]) && std::isfinite(f.P[k]) &&
                std::isfinite(f.p[k]))
        << "row " << k;
  }
  for (const auto* a : {&f.sigma_yy, &f.v, &f.u})
    for (double x : *a)
      ASSERT_TRUE(std::isfinite(x));
}

} // namespace

// ---------------------------------------------------------------------------
// Divergence. Simulation's constructor validates the scene, so a Courant
// number above the bound cannot be run; until a test hook exists, the run is
// made to blow up by planting a NaN in the state (SimulationTestAccess::set_state, a
// test access) from the after_step callback of run_scene at step 10. What is
// tested is the real path: detection in Simulation::step, RunError naming the
// step and the cell, and run_scene finishing the file as incomplete.
TEST(Divergence, ReportsStepAndCellAndKeepsAFileWithoutNaN) {
  for (auto scheme : {SurfaceScheme::Sbp, SurfaceScheme::Paper})
    for (bool huge : {false, true}) {
      SCOPED_TRACE(std::string(to_string(scheme)) + (huge ? " huge value" : " NaN"));
      const fs::path dir = fresh_dir(std::string("_") + to_string(scheme) + (huge ? "_huge" : "_nan"));
      Scene s;
      s.scheme.surface = scheme;
      s.scheme.active_region = false;
      s.grid.dx = 0.05;
      s.grid.width = s.grid.depth = 2.0;
      s.boundary.layer_cells = 10;
      s.time.t_end = 1.0;
      const int plant_step = 10, plant_i = 30;
      RunOptions opt;
      opt.output = (dir / "run.h5").string();
      opt.after_step = [&](const Simulation& sim, const RunRecorder&) {
        if (sim.step_index() != plant_step) return;
        std::vector<float> uf, vf;
        sim.compute_field(FieldKind::U, uf);
        sim.compute_field(FieldKind::V, vf);
        std::vector<double> u(uf.begin(), uf.end()), v(vf.begin(), vf.end());
        std::vector<double> u_prev = u, v_prev = v;
        // A NaN, or a velocity that leaves the 1e6 bound at once; on the
        // surface for the sbp closure, in row 1 for the paper's (whose
        // surface values are recomputed from row 1 at every step).
        const std::size_t k =
            static_cast<std::size_t>(plant_i) + (scheme == SurfaceScheme::Paper ? sim.nx() : 0);
        v[k] = huge ? 1e5 : std::nan("");
        v_prev[k] = huge ? -1e7 : std::nan("");
        // run_scene owns a non-const Simulation; the callback sees it as const.
        SimulationTestAccess::set_state(const_cast<Simulation&>(sim), u, v, u_prev, v_prev);
      };
      std::string what;
      try {
        run_scene(s, opt);
        FAIL() << "no RunError";
      } catch (const RunError& e) {
        what = e.what();
      }
      std::smatch m;
      ASSERT_TRUE(
          std::regex_search(what, m, std::regex(R"(diverged at step (\d+) .*cell \(i = (\d+), j = (\d+))")))
          << what;
      EXPECT_EQ(std::stoi(m[1]), plant_step + 1) << what;
      // The reported cell is the first bad one in scan order: next to the
      // planted one for the explicit sbp row; anywhere on the free surface
      // for the paper's closure, whose Gauss-Seidel sweep carries the value
      // along the whole surface chain within the step.
      if (scheme == SurfaceScheme::Sbp) {
        EXPECT_LE(std::abs(std::stoi(m[2]) - plant_i), 1) << what;
      } else {
        EXPECT_LE(std::stoi(m[2]), plant_i + 1) << what;
      }
      EXPECT_EQ(std::stoi(m[3]), 0) << what;
      EXPECT_FALSE(fs::exists(opt.output + ".partial"));
      const RunFile f = read_run_file(opt.output);
      EXPECT_FALSE(f.complete);
      EXPECT_EQ(f.t.size(), static_cast<std::size_t>(plant_step));
      EXPECT_EQ(f.steps_done, static_cast<long>(f.t.size())) << "steps_done counts the step that diverged";
      expect_consistent(f, s.dt());
      const auto summary = nlohmann::json::parse(f.summary_json);
      EXPECT_FALSE(summary["complete"].get<bool>());
      fs::remove_all(dir);
    }
}

// ---------------------------------------------------------------------------
// Corrupt and foreign files: read_run_file throws IoError with a message that
// names the file, and never crashes.

namespace {

std::string io_error(const std::string& path) {
  try {
    (void)read_run_file(path);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

void make_h5(const std::string& path, const char* format) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  if (format) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, std::strlen(format));
    const hid_t sp = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "format", t, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, format);
    H5Aclose(a);
    H5Sclose(sp);
    H5Tclose(t);
  }
  const hsize_t dims[1] = {3};
  const hid_t sp = H5Screate_simple(1, dims, nullptr);
  const hid_t d = H5Dcreate2(f, "data", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const double v[3] = {1, 2, 3};
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
  H5Dclose(d);
  H5Sclose(sp);
  H5Fclose(f);
}

} // namespace

TEST(CorruptFiles, ClearIoErrorNeverACrash) {
  const fs::path dir = fresh_dir();
  const std::string good = (dir / "good.h5").string();
  {
    Scene s;
    s.grid.dx = 0.05;
    s.boundary.layer_cells = 10;
    s.time.t_end = 0.5;
    s.output.snapshot_interval = 0.1;
    s.output.fields = {"u", "sigma_yy"};
    RunOptions opt;
    opt.output = good;
    run_scene(s, opt);
  }
  const std::string bytes = slurp(good);
  ASSERT_GT(bytes.size(), 4096u);
  auto write = [&](const std::string& name, const std::string& content) {
    const std::string p = (dir / name).string();
    std::ofstream(p, std::ios::binary) << content;
    return p;
  };
  struct Expect {
    std::string path, want;
  };
  std::vector<Expect> cases = {
      {write("empty.h5", ""), "not an HDF5 file"},
      {write("text.h5", "{\"not\": \"hdf5\"}\n"), "not an HDF5 file"},
      {write("zeros.h5", std::string(8192, '\0')), "not an HDF5 file"},
      {write("signature_only.h5", bytes.substr(0, 8)), ""},
      {write("superblock_only.h5", bytes.substr(0, 96)), ""},
      {write("truncated_1k.h5", bytes.substr(0, 1024)), ""},
      {write("truncated_10pc.h5", bytes.substr(0, bytes.size() / 10)), ""},
      {write("truncated_half.h5", bytes.substr(0, bytes.size() / 2)), ""},
      {(dir / "missing.h5").string(), "no such file"},
      {dir.string(), "is a directory"},
  };
  const std::string foreign = (dir / "foreign.h5").string(), other = (dir / "other_format.h5").string(),
                    empty_run = (dir / "empty_run.h5").string();
  make_h5(foreign, nullptr);
  make_h5(other, "netcdf4");
  make_h5(empty_run, "indentlab-run");
  cases.push_back({foreign, "not an IndentLab run"});
  cases.push_back({other, "not an IndentLab run"});
  cases.push_back({empty_run, "grid/x"});
  for (const auto& c : cases) {
    SCOPED_TRACE(c.path);
    const std::string msg = io_error(c.path);
    ASSERT_FALSE(msg.empty()) << "read without an error";
    EXPECT_NE(msg.find(c.path), std::string::npos) << msg;
    if (!c.want.empty()) {
      EXPECT_NE(msg.find(c.want), std::string::npos) << msg;
    }
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  // Bytes flipped at random places: an IoError naming the file or a
  // consistent read, never a crash. Run in a forked child that leaves with
  // _exit: HDF5 1.10 leaks (LeakSanitizer) and cannot shut down cleanly
  // ("HDF5: infinite loop closing library") after reading metadata with a
  // bad checksum, which would fail this process at exit under ASan.
  int pipefd[2];
  ASSERT_EQ(::pipe(pipefd), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(pipefd[0]);
    std::mt19937 rng(7);
    int counts[3] = {0, 0, 0}; // IoError, read, contract violated
    for (int trial = 0; trial < 60; ++trial) {
      std::string b = bytes;
      for (int k = 0; k < 16; ++k)
        b[std::uniform_int_distribution<std::size_t>(0, b.size() - 1)(rng)] ^=
            static_cast<char>(1 + rng() % 255);
      const std::string p = write("flipped.h5", b);
      try {
        const RunFile f = read_run_file(p);
        ++counts[f.sigma_yy.size() == f.t.size() * static_cast<std::size_t>(f.nx) ? 1 : 2];
      } catch (const IoError& e) {
        ++counts[std::string(e.what()).find(p) != std::string::npos ? 0 : 2];
      } catch (...) {
        ++counts[2];
      }
    }
    if (::write(pipefd[1], counts, sizeof counts) != static_cast<ssize_t>(sizeof counts)) ::_exit(3);
    ::_exit(0);
  }
  ::close(pipefd[1]);
  int counts[3] = {-1, -1, -1};
  const ssize_t got = ::read(pipefd[0], counts, sizeof counts);
  ::close(pipefd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the reader crashed: status " << status;
  ASSERT_EQ(got, static_cast<ssize_t>(sizeof counts));
  EXPECT_EQ(counts[2], 0) << "unclear error or inconsistent read";
  const int errors = counts[0], reads = counts[1];
  std::printf("flipped bytes: %d IoError, %d read\n", errors, reads);
  fs::remove_all(dir);
}
