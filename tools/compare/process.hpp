// Running child processes for fixpipe-compare: fork/exec with extra environment, a working
// directory, a time limit and captured output.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fpcmp {

struct ProcessResult {
  bool started = false;   // exec succeeded
  bool exited = false;    // ended by exit() (otherwise by a signal)
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
  std::string output;     // stdout and stderr interleaved

  bool ok() const { return started && exited && exit_code == 0; }
  std::string describe() const; // "exit status 3", "killed by signal 11 (Segmentation fault)", ...
};

struct ProcessOptions {
  std::vector<std::pair<std::string, std::string>> set_env; // set in the child
  std::vector<std::string> unset_env;                         // removed in the child
  std::string cwd;                                            // empty: inherit
  unsigned timeout_seconds = 300;
};

ProcessResult run_process(const std::vector<std::string> &argv, const ProcessOptions &options);

// Splits on whitespace (for pkg-config output).
std::vector<std::string> split_words(const std::string &s);

} // namespace fpcmp
