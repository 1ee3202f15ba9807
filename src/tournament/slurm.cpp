#include "gliders/tournament/slurm.h"

#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gliders/tournament/process.h"

namespace gliders::tournament {

namespace fs = std::filesystem;

CommandOutput run_command(const std::vector<std::string>& argv) {
  CommandOutput r;
  char tmpl[] = "/tmp/gliders-cmd-XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) return r;
  close(fd);
  SpawnOptions o;
  o.stdout_path = tmpl;
  o.stderr_path = tmpl;
  o.new_session = false;
  auto pid = spawn_process(argv, o);
  if (pid) {
    int st = 0;
    while (waitpid(*pid, &st, 0) < 0 && errno == EINTR) {
    }
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  std::ifstream in(tmpl);
  std::stringstream ss;
  ss << in.rdbuf();
  r.text = ss.str();
  unlink(tmpl);
  return r;
}

std::string array_job_script(const std::vector<std::string>& run_scripts) {
  std::string s = "#!/bin/sh\n# A gliders tournament job array: task k plays one game.\ncase \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t k = 0; k < run_scripts.size(); ++k)
    s += fmt::format("  {}) exec /bin/sh {} ;;\n", k, shell_quote(run_scripts[k]));
  s += "  *) echo \"no game for task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  return s;
}

Result<std::string> sbatch_array(const std::string& script, int tasks, const std::string& log_dir,
                                 const std::vector<std::string>& extra_args, double time_limit_s) {
  if (tasks <= 0) return fail("sbatch", 0, "no tasks");
  std::vector<std::string> argv = {"sbatch", "--parsable", fmt::format("--array=0-{}", tasks - 1),
                                   "--job-name=gliders-tournament",
                                   "--output=" + (fs::path(log_dir) / "%A_%a.out").string()};
  // The task's own timeout kills the game first; Slurm's limit is the backstop.
  const long minutes = std::max(1L, std::lround(std::ceil((time_limit_s + 60) / 60)));
  argv.push_back(fmt::format("--time={}", minutes));
  for (const auto& a : extra_args) argv.push_back(a);
  argv.push_back(script);
  CommandOutput out = run_command(argv);
  std::string text = out.text;
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  if (out.status != 0) return fail("sbatch", 0, fmt::format("failed (status {}): {}", out.status, text));
  // --parsable prints "JOBID" or "JOBID;CLUSTER" (after any warning lines).
  const auto nl = text.rfind('\n');
  std::string id = nl == std::string::npos ? text : text.substr(nl + 1);
  id = id.substr(0, id.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    return fail("sbatch", 0, "unexpected output: " + text);
  return id;
}

bool slurm_job_alive(const std::string& job) {
  CommandOutput out = run_command({"squeue", "-h", "-j", job, "-o", "%i %T"});
  if (out.status != 0) {
    // A job that has left the controller's memory is "Invalid job id": gone, not a glitch.
    return out.text.find("Invalid job id") == std::string::npos;
  }
  return out.text.find_first_not_of(" \n\r\t") != std::string::npos;
}

void scancel(const std::string& job) { run_command({"scancel", job}); }

Result<TaskResult> parse_task_result(const std::string& json_text) {
  const auto j = nlohmann::json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail("result.json", 0, "not a JSON object");
  TaskResult r;
  try {
    r.exit_code = j.at("exit").get<int>();
    r.start = j.value("start", 0.0);
    r.end = j.value("end", 0.0);
  } catch (const std::exception& e) {
    return fail("result.json", 0, e.what());
  }
  return r;
}

}  // namespace gliders::tournament
