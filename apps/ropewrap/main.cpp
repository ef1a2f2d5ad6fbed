// ropewrap: the one command-line tool (DESIGN §1). Subcommands register themselves from the
// files beside this one; `ropewrap --help` lists them.

#include <CLI/CLI.hpp>
#include <filesystem>

#include "perceive.hpp"
#include "plan.hpp"
#include "session_commands.hpp"
#include "sim_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ropewrap: robotic rope wrapping by perception-motion synergy"};
  app.require_subcommand(1);
  int exit_code = 0;
  ropewrap::app::add_sim_commands(app, exit_code);
  ropewrap::app::add_perceive_command(app, exit_code);
  ropewrap::app::add_plan_command(app, exit_code);
  // the experiment runs sessions as child processes of this very binary
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  ropewrap::app::add_session_commands(app, exit_code, ec ? std::string(argv[0]) : self.string());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}
