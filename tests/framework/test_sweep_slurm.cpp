// The sharded sweep as a Slurm job array, for real: a one-node cluster on localhost (munged,
// slurmctld, slurmd from Debian's slurm-wlm, started and stopped by this test with their own
// config, sockets and ports under a temp dir), `sbatch --array` running one shard per task, then
// `homesight merge` — which must give the unsharded sweep's table byte for byte.
// Skipped (with a message) when the Slurm or munge binaries are missing or we are not root.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

const char* kPipeline = R"(pipeline: sweep_slurm
sources:
  train: {type: test.counter, params: {count: 4}}
  test: {type: test.counter, params: {count: 5}}
nodes:
  feat: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  model: {type: test.mean_model, inputs: {x: feat.y}}
  met: {type: test.metric_user, inputs: {x: model.y}}
  out: {type: test.collect, inputs: {x: met.y}}
)";

bool on_path(const std::string& tool) { return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0; }

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int sh(const std::string& script_path) {
  const int status = std::system(("sh " + quote(script_path)).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Stops the daemons this test started (by their pid files), whatever happens in the test, and
// waits (at most 10 s each) until they are gone, so they write nothing into the removed temp dir.
struct Cluster {
  std::string dir;
  ~Cluster() {
    for (const char* pid : {"slurmd.pid", "slurmctld.pid", "munged.pid"}) {
      const std::string file = quote(dir + "/" + pid);
      std::system(("[ -f " + file + " ] || exit 0; p=$(cat " + file + "); kill $p 2>/dev/null; i=0; " +
                   "while s=$(ps -o stat= -p $p 2>/dev/null) && [ -n \"$s\" ] && [ \"${s#Z}\" = \"$s\" ] && " +
                   "[ $i -lt 100 ]; do i=$((i+1)); sleep 0.1; done; true")
                      .c_str());
    }
  }
};

}  // namespace

TEST_CASE("a sweep's shards as a Slurm job array merge into the unsharded table") {
  for (const char* tool : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo"})
    if (!on_path(tool)) {
      MESSAGE("skipped: " << tool
                          << " not found (apt-get install slurm-wlm); the sharded path is tested with local "
                             "processes in test_sweep_cli.cpp");
      return;
    }
  if (geteuid() != 0) {
    MESSAGE("skipped: a local Slurm cluster needs root (slurmd)");
    return;
  }
  test::TempDir dir("hs-slurm");
  const std::string d = dir.path();
  test::write_file(dir / "p.yaml", kPipeline);
  const std::string cli =
      quote(test::binary_dir() + "/bin/homesight") + " --plugin-path " + quote(test::test_plugin_dir());
  const std::string axes = "--grid feat.factor=1,2,3 --grid met.metric=absolute,squared";

  // The reference: the same sweep, unsharded.
  test::write_file(dir / "whole.sh", cli + " sweep " + quote(dir / "p.yaml") + " " + axes + " --out " +
                                         quote(dir / "whole") + " --cache " + quote(dir / "cache-whole") + "\n");
  REQUIRE(sh(dir / "whole.sh") == 0);

  // Ports off the usual 6817/6818, so a real cluster on this machine is left alone.
  const int port = 20000 + int(getpid() % 20000);
  Cluster cluster{d};
  fs::create_directories(dir / "state");
  fs::create_directories(dir / "spool");
  test::write_file(dir / "slurm.conf",
                   "ClusterName=homesighttest\nSlurmctldHost=localhost\n"
                   "SlurmctldPort=" +
                       std::to_string(port) + "\nSlurmdPort=" + std::to_string(port + 1) +
                       "\n"
                       "AuthType=auth/munge\nAuthInfo=socket=" +
                       d +
                       "/munge.sock\nCredType=cred/munge\n"
                       "StateSaveLocation=" +
                       d + "/state\nSlurmdSpoolDir=" + d +
                       "/spool\n"
                       "SlurmctldPidFile=" +
                       d + "/slurmctld.pid\nSlurmdPidFile=" + d +
                       "/slurmd.pid\n"
                       "SlurmctldLogFile=" +
                       d + "/slurmctld.log\nSlurmdLogFile=" + d +
                       "/slurmd.log\n"
                       "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                       "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\nReturnToService=2\n"
                       "SlurmUser=root\nSlurmdUser=root\nMpiDefault=none\nJobAcctGatherType=jobacct_gather/none\n"
                       "AccountingStorageType=accounting_storage/none\n"
                       "NodeName=localhost CPUs=" +
                       std::to_string(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN))) +
                       " State=UNKNOWN\nPartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n");
  // The job script, as docs/sweeps.md shows it: one shard per array task.
  test::write_file(dir / "sweep.sbatch", "#!/bin/sh\n#SBATCH --array=0-2\n#SBATCH --output=" + d + "/task-%a.log\n" +
                                             cli + " sweep " + quote(dir / "p.yaml") + " " + axes +
                                             " --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" + " --out " +
                                             quote(d) + "/shard-$SLURM_ARRAY_TASK_ID --cache " +
                                             quote(dir / "cache-shared") + "\n");
  const std::string env = "export SLURM_CONF=" + quote(dir / "slurm.conf") + "\ncd " + quote(d) + "\n";
  test::write_file(
      dir / "start.sh",
      env +
          "dd if=/dev/urandom of=munge.key bs=1024 count=1 2>/dev/null && chmod 600 munge.key\n"
          "munged -f -S \"$PWD/munge.sock\" --key-file=\"$PWD/munge.key\" --log-file=\"$PWD/munged.log\" "
          "--pid-file=\"$PWD/munged.pid\" --seed-file=\"$PWD/munged.seed\" || exit 10\n"
          "slurmctld -f \"$SLURM_CONF\" || exit 11\n"
          "slurmd -f \"$SLURM_CONF\" -N localhost || exit 12\n"
          // Wait (at most a minute) for the node to come up idle.
          "i=0; until sinfo -h -o %t 2>/dev/null | grep -q idle; do i=$((i+1)); [ $i -gt 120 ] && exit 13; "
          "sleep 0.5; done\n");
  const int started = sh(dir / "start.sh");
  INFO("start.sh exit " << started << "\n"
                        << test::read_file(dir / "slurmctld.log") << test::read_file(dir / "slurmd.log")
                        << test::read_file(dir / "munged.log"));
  REQUIRE(started == 0);

  test::write_file(dir / "submit.sh", env + "sbatch --wait --parsable sweep.sbatch > job.id\n");
  const int submitted = sh(dir / "submit.sh");
  const std::string logs =
      test::read_file(dir / "task-0.log") + test::read_file(dir / "task-1.log") + test::read_file(dir / "task-2.log");
  INFO(logs);
  REQUIRE(submitted == 0);
  // Each task ran its own share: 6 points in 3 shards of 2.
  for (int s = 0; s < 3; ++s) {
    CHECK(test::read_file(dir / ("task-" + std::to_string(s) + ".log"))
              .find("shard " + std::to_string(s) + "/3 runs 2") != std::string::npos);
    CHECK(fs::exists(dir / ("shard-" + std::to_string(s) + "/table.csv")));
  }

  const auto merged = test::run_cli({"--plugin-path", test::test_plugin_dir(), "merge", dir / "shard-0",
                                     dir / "shard-1", dir / "shard-2", "--out", dir / "merged"});
  INFO(merged.err);
  REQUIRE(merged.exit_code == 0);
  const std::string table = test::read_file(dir / "whole/table.csv");
  CHECK(table.find("5,3,squared,ok,5,0,") != std::string::npos);
  CHECK(test::read_file(dir / "merged/table.csv") == table);
  CHECK(test::read_file(dir / "merged/table.md") == test::read_file(dir / "whole/table.md"));
}
