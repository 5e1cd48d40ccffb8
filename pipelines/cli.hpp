// The jetgroove command set: one entry per command, each with its usage and options.
#pragma once
#include <string>
#include <vector>

#include "pipelines/args.hpp"

namespace jetgroove::pipelines {

struct Command {
  std::string name;
  std::string summary;               // one line for `jetgroove --help`
  std::string usage;                 // "jetgroove run [CASE] [options]"
  std::string details;               // paragraph for `jetgroove CMD --help`
  std::vector<OptionSpec> options;
  int (*run)(const Args& args);      // returns the exit code
};

// The closed set of commands, filled in one place (cli.cpp).
const std::vector<Command>& commands();

// Entry point used by main(): dispatches argv, prints help, maps errors to exit codes.
int run_cli(int argc, char** argv);

}  // namespace jetgroove::pipelines
