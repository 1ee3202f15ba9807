#pragma once
// The Slurm side of `gliders tournament --slurm`: every game is one task of a job array
// (sbatch --array=0-(N-1)); a task runs the game's own run.sh, which plays the game with the same
// command line a local worker would run and leaves result.json (exit status, start, end) in the
// game directory. The runner polls those files and squeue, and records the games as locally.
#include <string>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::tournament {

/// Runs a command (argv, no shell), returning its exit status and stdout+stderr.
struct CommandOutput {
  int status = -1;  ///< exit status; -1 when it could not be run or was killed
  std::string text;
};
CommandOutput run_command(const std::vector<std::string>& argv);

/// The job script of an array whose task k runs run_scripts[k].
std::string array_job_script(const std::vector<std::string>& run_scripts);

/// Submits `script` as an array of `tasks` tasks; returns the job id. Task output goes to
/// `log_dir`/JOB_TASK.out.
Result<std::string> sbatch_array(const std::string& script, int tasks, const std::string& log_dir,
                                 const std::vector<std::string>& extra_args, double time_limit_s);

/// True while squeue still lists any task of `job` (pending, running or completing).
/// An error of squeue itself (controller down) counts as alive, so a glitch loses no game.
bool slurm_job_alive(const std::string& job);

void scancel(const std::string& job);

/// Reads a task's result.json: {"exit": N, "start": T0, "end": T1}.
struct TaskResult {
  int exit_code = -1;
  double start = 0, end = 0;
};
Result<TaskResult> parse_task_result(const std::string& json_text);

}  // namespace gliders::tournament
