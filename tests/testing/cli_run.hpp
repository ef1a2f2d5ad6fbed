#pragma once
// Runs the ropewrap CLI as a user would (stdout and stderr together) and returns its exit code.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace ropewrap::testing {

struct CliRun {
  int code;
  std::string output;
};

inline CliRun run_cli(const std::string& args) {
  const std::string cmd = std::string(ROPEWRAP_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (p && fgets(buf, sizeof(buf), p)) out += buf;
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace ropewrap::testing
