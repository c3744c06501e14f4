// When a student's shader hangs the renderer or crashes the process, the
// check cannot go on in that process: a thread stuck in the driver never
// returns, and after a SIGSEGV nothing is safe. So `check` starts itself
// again, with the same arguments plus `--settled TASK=VERDICT:DETAIL`: the
// new process gives that task its verdict without running it and grades
// every other task. Each relaunch settles one more task, so they end.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "shadergrade/pipeline.hpp"

namespace sg::cli {

// Reads this process's command line and installs the crash handler; after
// it, a crash during a task (SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT)
// relaunches with that task settled as `crash`. `grader` must outlive the
// check. Without a readable /proc/self/cmdline it does nothing.
void arm_relaunch(const Grader& grader);

// Relaunches with `task` settled as `timeout`; returns only when that is
// not possible (never armed, or exec failed). Safe from any thread.
void relaunch_after_timeout(const std::string& task, const std::string& detail);

// The --settled values, "phong=timeout:stopped after 10 s" and
// "phong=crash:11", as the grader takes them; `errors` gets the malformed.
std::map<std::string, Grader::Settled> parse_settled(const std::vector<std::string>& values,
                                                     std::vector<std::string>& errors);

}  // namespace sg::cli
