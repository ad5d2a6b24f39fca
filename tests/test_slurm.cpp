// indentlab-sweep --emit slurm end to end against a REAL single-node Slurm
// that this test starts and stops itself: munged (as user
// munge, key from mungekey -c), slurmctld and slurmd from Debian 12's
// packages with a minimal slurm.conf in a temporary directory. The table the
// job array leaves must equal the one a local run of the same SPEC leaves
// (every column but wall_seconds). Skipped, with the reason printed, where
// Slurm cannot start here (not root, packages missing, daemons not coming up).

#include <gtest/gtest.h>

#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "indentlab/sweep.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string which(const std::string& name) {
  for (const char* dir : {"/usr/sbin", "/usr/bin", "/sbin", "/bin", "/usr/local/sbin", "/usr/local/bin"}) {
    const fs::path p = fs::path(dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  int port = 0;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

/// Start argv as a child (stdout/stderr to log); returns its pid.
pid_t spawn(const std::vector<std::string>& argv, const fs::path& log, const std::string& slurm_conf) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("SLURM_CONF", slurm_conf.c_str(), 1);
    std::FILE* f = std::fopen(log.c_str(), "w");
    if (f) {
      ::dup2(::fileno(f), 1);
      ::dup2(::fileno(f), 2);
    }
    std::vector<char*> args;
    for (const auto& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

int shell(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::vector<std::string> rows_without_wall(const fs::path& csv) {
  // Drop the wall_seconds column (index 9 + number of axes - 1; here one axis: 10th field).
  std::vector<std::string> out;
  std::stringstream ss(slurp(csv));
  for (std::string line; std::getline(ss, line);) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');)
      f.push_back(x);
    if (f.size() > 9) f.erase(f.begin() + 9);
    std::string joined;
    for (const auto& x : f)
      joined += x + ",";
    out.push_back(joined);
  }
  return out;
}

class SlurmCluster : public ::testing::Test {
protected:
  void TearDown() override {
    if (!conf_.empty())
      shell("SLURM_CONF=" + conf_ + " " + which("scancel") + " --quiet --user=root >/dev/null 2>&1");
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) {
      ::kill(*it, SIGTERM);
      for (int k = 0; k < 50; ++k) {
        if (::waitpid(*it, nullptr, WNOHANG) == *it) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (k == 49) {
          ::kill(*it, SIGKILL);
          ::waitpid(*it, nullptr, 0);
        }
      }
    }
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  /// Empty when the cluster is up; else why it cannot start here.
  std::string start() {
    if (::geteuid() != 0) return "not root: slurmd and munged need root here";
    for (const char* p :
         {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "sinfo", "scancel", "runuser"})
      if (which(p).empty())
        return std::string(p) + " not found (Debian 12 packages slurmctld slurmd slurm-client munge)";
    passwd* munge = ::getpwnam("munge");
    if (!munge) return "no user munge";
    char tmpl[] = "/tmp/indentlab_slurm_XXXXXX";
    if (!::mkdtemp(tmpl)) return "cannot create a temporary directory";
    dir_ = tmpl;
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
    const fs::path m = dir_ / "munge";
    fs::create_directories(m);
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "spool");
    if (::chown(m.c_str(), munge->pw_uid, munge->pw_gid) != 0) return "cannot chown the munge directory";
    fs::permissions(m, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    const std::string key = (m / "munge.key").string(), socket = (m / "munge.socket").string();
    if (shell(which("runuser") + " -u munge -- " + which("mungekey") + " -c -k " + key +
              " >/dev/null 2>&1") != 0)
      return "mungekey -c failed";
    pids_.push_back(
        spawn({which("runuser"), "-u", "munge", "--", which("munged"), "-F", "--force", "--key-file=" + key,
               "--socket=" + socket, "--pid-file=" + (m / "munged.pid").string(),
               "--log-file=" + (m / "munged.log").string(), "--seed-file=" + (m / "munged.seed").string()},
              dir_ / "munged.out", ""));
    for (int k = 0; k < 50 && !fs::exists(socket); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!fs::exists(socket)) return "munged did not start: " + slurp(dir_ / "munged.out");

    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::string h = host;
    h = h.substr(0, h.find('.'));
    const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
    conf_ = (dir_ / "slurm.conf").string();
    std::ofstream c(conf_);
    c << "ClusterName=indentlab\n"
      << "SlurmctldHost=" << h << "(127.0.0.1)\n"
      << "SlurmctldPort=" << free_port() << "\nSlurmdPort=" << free_port() << "\n"
      << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << socket << "\n"
      << "SlurmUser=root\nSlurmdUser=root\n"
      << "StateSaveLocation=" << (dir_ / "state").string() << "\nSlurmdSpoolDir=" << (dir_ / "spool").string()
      << "\n"
      << "SlurmctldPidFile=" << (dir_ / "slurmctld.pid").string()
      << "\nSlurmdPidFile=" << (dir_ / "slurmd.pid").string() << "\n"
      << "SlurmctldLogFile=" << (dir_ / "slurmctld.log").string()
      << "\nSlurmdLogFile=" << (dir_ / "slurmd.log").string() << "\n"
      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
      << "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
      << "ReturnToService=2\nMpiDefault=none\nJobAcctGatherType=jobacct_gather/none\n"
      << "AccountingStorageType=accounting_storage/none\nJobCompType=jobcomp/none\n"
      << "NodeName=" << h << " NodeAddr=127.0.0.1 CPUs=" << cpus << " State=UNKNOWN\n"
      << "PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
    c.close();
    pids_.push_back(spawn({which("slurmctld"), "-D", "-f", conf_}, dir_ / "slurmctld.out", conf_));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    pids_.push_back(spawn({which("slurmd"), "-D", "-f", conf_}, dir_ / "slurmd.out", conf_));
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (Clock::now() < deadline) {
      shell("SLURM_CONF=" + conf_ + " " + which("sinfo") + " -h -o %T > " + (dir_ / "sinfo").string() +
            " 2>&1");
      if (slurp(dir_ / "sinfo").rfind("idle", 0) == 0) return "";
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return "the node did not become idle within 60 s: " + slurp(dir_ / "sinfo") + " / " +
           slurp(dir_ / "slurmctld.out").substr(0, 400);
  }

  fs::path dir_;
  std::string conf_;
  std::vector<pid_t> pids_;
};

} // namespace

TEST_F(SlurmCluster, JobArrayFillsTheSameTableAsALocalRun) {
  const std::string why = start();
  if (!why.empty()) {
    std::printf("SKIPPED: Slurm cannot start here: %s\n", why.c_str());
    GTEST_SKIP() << "Slurm cannot start here: " << why;
  }
  const fs::path spec = dir_ / "spec.json";
  std::ofstream(spec) << R"({"name": "slurm-e2e",
    "set": {"material.kappa": 0.27, "punch.tan_theta": 0.15, "output.snapshot_interval": 0, "scheme.threads": 1},
    "axes": {"motion.V": [0.04, 0.05, 0.06, 0.09, 0.12, 0.18, 0.21]},
    "accuracy": 0.003})";
  const std::string exe = INDENTLAB_SWEEP_EXE;

  auto t0 = Clock::now();
  ASSERT_EQ(shell(exe + " " + spec.string() + " --out " + (dir_ / "local").string() + " --jobs 1 --quiet"),
            0);
  const double local = std::chrono::duration<double>(Clock::now() - t0).count();

  const fs::path out = dir_ / "cluster";
  ASSERT_EQ(shell(exe + " " + spec.string() + " --out " + out.string() + " --emit slurm --tasks 3 > " +
                  (dir_ / "emit.out").string()),
            0);
  ASSERT_TRUE(fs::exists(out / "sweep.sbatch"));
  EXPECT_NE(slurp(out / "sweep.sbatch").find("#SBATCH --array=0-2"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "results.csv")); // nothing ran yet
  t0 = Clock::now();
  const int rc = shell("SLURM_CONF=" + conf_ + " timeout 600 " + which("sbatch") + " --wait " +
                       (out / "sweep.sbatch").string() + " > " + (dir_ / "sbatch.out").string() + " 2>&1");
  const double cluster = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_EQ(rc, 0) << slurp(dir_ / "sbatch.out") << slurp(out / "slurm" / "task_0.out");
  std::printf("local run %.2f s; Slurm job array (3 tasks, sbatch --wait) %.2f s\n", local, cluster);
  RecordProperty("local_seconds", std::to_string(local));
  RecordProperty("slurm_seconds", std::to_string(cluster));

  // Every task ran its chunk; the last one merged the table.
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(fs::exists(out / "parts" / ("task_" + std::to_string(k) + ".done"))) << k;
  ASSERT_TRUE(fs::exists(out / "results.csv"));
  EXPECT_TRUE(fs::exists(out / "results.h5"));
  const auto a = rows_without_wall(dir_ / "local" / "results.csv");
  const auto b = rows_without_wall(out / "results.csv");
  ASSERT_EQ(a.size(), 8u); // header + 7 rows
  EXPECT_EQ(a, b);
  const indentlab::SweepSpec s = indentlab::sweep_spec_from_file(spec.string());
  const auto rows = indentlab::read_sweep_csv((out / "results.csv").string(), indentlab::sweep_columns(s));
  for (const auto& r : rows)
    EXPECT_EQ(r.status, "ok") << r.case_index << " " << r.message;
}
