// `gliders tournament --slurm` on a single-host Slurm cluster that the test builds in a temp
// directory: a munge key, munged, slurmctld and slurmd (Debian packages, installed by
// scripts/setup), each started and stopped by PID. Four short fast-mode games run as one job
// array; the rows must be in the SQLite store as for a local run, and a rerun resumes.
#include <gtest/gtest.h>
#include <pwd.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>
#include <thread>

#include "e2e_support.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string find_binary(const std::string& name) {
  for (const char* dir : {"/usr/sbin", "/usr/bin", "/usr/local/sbin", "/usr/local/bin", "/sbin", "/bin"}) {
    const fs::path p = fs::path(dir) / name;
    if (access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

struct Cluster {
  fs::path dir;
  pid_t munged = 0, ctld = 0, slurmd = 0;
  std::string conf;
  std::string error;

  ~Cluster() {
    // Jobs first (their slurmstepd), then the daemons, each by its PID.
    if (!conf.empty() && ctld > 0) {
      setenv("SLURM_CONF", conf.c_str(), 1);
      const pid_t c = e2e::start({"scancel", "--full", "-u", user()}, dir / "scancel.txt");
      e2e::wait_bounded(c, std::chrono::seconds(10));
    }
    e2e::stop(slurmd);
    e2e::stop(ctld);
    e2e::stop(munged);
    std::error_code ec;
    fs::remove_all(dir, ec);
  }

  static std::string user() {
    const passwd* pw = getpwuid(getuid());
    return pw ? pw->pw_name : "root";
  }

  bool wait_for(const std::function<bool()>& ok, std::chrono::seconds limit) {
    const auto t0 = Clock::now();
    while (Clock::now() - t0 < limit) {
      if (ok()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }

  bool up(const std::string& mungekey, const std::string& munged_bin, const std::string& ctld_bin,
          const std::string& slurmd_bin) {
    dir = fs::temp_directory_path() / ("gliders-slurm-e2e-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "state");
    fs::create_directories(dir / "spool");
    fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                             fs::perms::others_read | fs::perms::others_exec);
    const std::string key = (dir / "munge.key").string(), sock = (dir / "munge.sock").string();
    pid_t k = e2e::start({mungekey, "--create", "--keyfile=" + key}, dir / "mungekey.txt");
    if (e2e::wait_bounded(k, std::chrono::seconds(10)) != 0) return (error = "mungekey: " + e2e::read_text(dir / "mungekey.txt")), false;
    munged = e2e::start({munged_bin, "-F", "--force", "--socket=" + sock, "--key-file=" + key,
                         "--pid-file=" + (dir / "munged.pid").string(), "--log-file=" + (dir / "munged.log").string(),
                         "--seed-file=" + (dir / "munged.seed").string()},
                        dir / "munged.txt");
    if (!wait_for([&] { return fs::exists(sock); }, std::chrono::seconds(10)))
      return (error = "munged did not start: " + e2e::read_text(dir / "munged.txt")), false;
    const int ports = e2e::free_ports(26000 + static_cast<int>(getpid() % 500) * 2, 2, true);
    conf = (dir / "slurm.conf").string();
    std::ofstream(conf) << "ClusterName=gliderstest\nSlurmctldHost=localhost\n"
                        << "SlurmctldPort=" << ports << "\nSlurmdPort=" << ports + 1 << "\n"
                        << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << sock << "\n"
                        << "SlurmUser=" << user() << "\nSlurmdUser=" << user() << "\n"
                        << "StateSaveLocation=" << (dir / "state").string() << "\n"
                        << "SlurmdSpoolDir=" << (dir / "spool").string() << "\n"
                        << "SlurmctldPidFile=" << (dir / "slurmctld.pid").string() << "\n"
                        << "SlurmdPidFile=" << (dir / "slurmd.pid").string() << "\n"
                        << "SlurmctldLogFile=" << (dir / "slurmctld.log").string() << "\n"
                        << "SlurmdLogFile=" << (dir / "slurmd.log").string() << "\n"
                        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                        << "JobAcctGatherType=jobacct_gather/none\nSelectType=select/cons_tres\n"
                        << "SelectTypeParameters=CR_CPU\nSchedulerType=sched/builtin\nMpiDefault=none\n"
                        << "ReturnToService=2\nMinJobAge=30\n"
                        << "NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
                        << "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
    setenv("SLURM_CONF", conf.c_str(), 1);
    ctld = e2e::start({ctld_bin, "-D", "-f", conf}, dir / "slurmctld.txt");
    slurmd = e2e::start({slurmd_bin, "-D", "-N", "localhost", "-f", conf}, dir / "slurmd.txt");
    const bool idle = wait_for(
        [&] {
          const pid_t s = e2e::start({"sinfo", "-h", "-o", "%t"}, dir / "sinfo.txt");
          e2e::wait_bounded(s, std::chrono::seconds(10));
          const std::string t = e2e::read_text(dir / "sinfo.txt");
          fs::remove(dir / "sinfo.txt");
          return t.find("idle") != std::string::npos;
        },
        std::chrono::seconds(20));
    if (!idle)
      return (error = "the node did not become idle: " + e2e::read_text(dir / "slurmctld.txt") +
                      e2e::read_text(dir / "slurmd.txt")),
             false;
    return true;
  }
};

}  // namespace

TEST(TournamentSlurmE2E, JobArrayGamesLandInTheStore) {
  const std::string mungekey = find_binary("mungekey"), munged = find_binary("munged"),
                    ctld = find_binary("slurmctld"), slurmd = find_binary("slurmd"), sbatch = find_binary("sbatch");
  if (mungekey.empty() || munged.empty() || ctld.empty() || slurmd.empty() || sbatch.empty())
    GTEST_SKIP() << "Slurm/munge binaries not installed (mungekey, munged, slurmctld, slurmd, sbatch; Debian "
                    "packages munge slurmctld slurmd slurm-client, see scripts/setup)";
  Cluster cluster;
  ASSERT_TRUE(cluster.up(mungekey, munged, ctld, slurmd)) << cluster.error;

  const fs::path out = cluster.dir / "t";
  const std::vector<std::string> args = {GLIDERS_BIN, "tournament", "--left", "base", "--right", "base", "--games",
                                         "4", "--seed", "3", "--out", out.string(), "--slurm", "--game-timeout", "60",
                                         "server::half_time=10", "server::nr_extra_halfs=0",
                                         "server::penalty_shoot_outs=false"};
  pid_t p = e2e::start(args, cluster.dir / "tournament.txt");
  int st = e2e::wait_bounded(p, std::chrono::seconds(50));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(cluster.dir / "tournament.txt");
  const auto r = e2e::rows(out / "results.sqlite");
  ASSERT_EQ(r.size(), 4u) << e2e::read_text(cluster.dir / "tournament.txt");
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE("game " + std::to_string(i));
    EXPECT_EQ(r[i].idx, i);
    EXPECT_EQ(r[i].status, "ok") << r[i].reason;
    EXPECT_EQ(r[i].a_left, i % 2 == 0 ? 1 : 0);
    EXPECT_EQ(r[i].gd, r[i].score_a - r[i].score_b);
    EXPECT_GT(r[i].duration, 0);
    EXPECT_TRUE(fs::exists(r[i].rcg)) << r[i].rcg;
    EXPECT_TRUE(fs::exists(out / "games" / ("game_000" + std::to_string(i)) / "result.json"));
  }
  // The same command again submits nothing and changes nothing.
  p = e2e::start(args, cluster.dir / "again.txt");
  st = e2e::wait_bounded(p, std::chrono::seconds(20));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(cluster.dir / "again.txt");
  const auto again = e2e::rows(out / "results.sqlite");
  ASSERT_EQ(again.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(again[i].duration, r[i].duration);
  std::ifstream jobs(out / "slurm" / "jobs.txt");
  int lines = 0;
  for (std::string l; std::getline(jobs, l);) ++lines;
  EXPECT_EQ(lines, 1) << "the rerun submitted again";

  // Network games as tasks: a team directory against a built-in team, each task on its own ports.
  const std::string name = "sl" + std::to_string(getpid() % 100000);
  const fs::path team = cluster.dir / name;
  fs::create_directories(team);
  std::ofstream(team / "start.sh") << "#!/bin/sh\nexec /bin/sh '" GLIDERS_SOURCE_DIR "/team/start.sh' -b '" GLIDERS_BIN
                                      "' \"$@\"\n";
  const int port = e2e::free_ports(22000 + static_cast<int>(getpid() % 300) * 30, 12, false);
  const fs::path net = cluster.dir / "net";
  p = e2e::start({GLIDERS_BIN, "tournament", "--left", team.string(), "--right", "base", "--games", "2", "--out",
                  net.string(), "--slurm", "--game-timeout", "40", "--port-base", std::to_string(port),
                  "server::half_time=5", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"},
                 cluster.dir / "net.txt");
  st = e2e::wait_bounded(p, std::chrono::seconds(45));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(cluster.dir / "net.txt");
  const auto n = e2e::rows(net / "results.sqlite");
  ASSERT_EQ(n.size(), 2u) << e2e::read_text(cluster.dir / "net.txt");
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(n[i].status, "ok") << "game " << i << ": " << n[i].reason;
    EXPECT_EQ(n[i].a_left, i == 0 ? 1 : 0);
    EXPECT_NE(fs::path(n[i].rcg).filename().string().find(name + "_" + std::to_string(n[i].score_a)),
              std::string::npos)
        << n[i].rcg;
  }
  EXPECT_TRUE(e2e::processes_with("--team " + name + " ").empty()) << "a player of the directory team is left";
}

// Without a cluster: stand-ins for sbatch (runs task 0 only, at once) and squeue (the job is
// gone), so a task that never ran must be recorded failed with the reason, and the run ends.
TEST(TournamentSlurmE2E, TaskWithoutResultIsRecordedFailed) {
  const fs::path dir = fs::temp_directory_path() / ("gliders-slurm-fake-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "bin");
  std::ofstream(dir / "bin" / "sbatch") << "#!/bin/sh\nfor last; do :; done\n"
                                           "SLURM_ARRAY_TASK_ID=0 /bin/sh \"$last\" > /dev/null 2>&1\necho 42\n";
  std::ofstream(dir / "bin" / "squeue") << "#!/bin/sh\nexit 0\n";
  std::ofstream(dir / "bin" / "scancel") << "#!/bin/sh\nexit 0\n";
  for (const char* b : {"sbatch", "squeue", "scancel"}) fs::permissions(dir / "bin" / b, fs::perms::owner_all);
  const std::string old_path = getenv("PATH") ? getenv("PATH") : "/usr/bin:/bin";
  setenv("PATH", ((dir / "bin").string() + ":" + old_path).c_str(), 1);
  const fs::path out = dir / "t";
  const pid_t p = e2e::start({GLIDERS_BIN, "tournament", "--left", "base", "--right", "base", "--games", "2", "--out",
                              out.string(), "--slurm", "--game-timeout", "30", "server::half_time=5",
                              "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"},
                             dir / "tournament.txt");
  const int st = e2e::wait_bounded(p, std::chrono::seconds(40));
  setenv("PATH", old_path.c_str(), 1);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(dir / "tournament.txt");
  const auto r = e2e::rows(out / "results.sqlite");
  ASSERT_EQ(r.size(), 2u) << e2e::read_text(dir / "tournament.txt");
  EXPECT_EQ(r[0].status, "ok") << r[0].reason;
  EXPECT_EQ(r[1].status, "failed");
  EXPECT_NE(r[1].reason.find("job 42 ended without a result"), std::string::npos) << r[1].reason;
  fs::remove_all(dir);
}
