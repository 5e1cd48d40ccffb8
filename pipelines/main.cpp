// The jetgroove executable.
#include "pipelines/cli.hpp"

int main(int argc, char** argv) { return jetgroove::pipelines::run_cli(argc, argv); }
