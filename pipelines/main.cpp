// The jetgroove executable.
#include "pipelines/build_info.hpp"
#include "pipelines/cli.hpp"

int main(int argc, char** argv) {
  jetgroove::pipelines::register_build_info();
  return jetgroove::pipelines::run_cli(argc, argv);
}
