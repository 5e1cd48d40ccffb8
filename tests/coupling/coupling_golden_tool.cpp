// Maintenance tool for the committed coupling test data (not a test):
//   coupling_golden_tool profiles OUT.h5      write the synthetic benchmark profiles
//   coupling_golden_tool extract IN.h5 OUT.h5 S1 [S2 ...]  copy the profiles at standoffs
//       S1, S2 ... [m] of a pressure_profiles.h5 (e.g. an OpenFOAM series) into OUT.h5
//   coupling_golden_tool golden REFERENCE_DIR  rerun REFERENCE_DIR/case.yaml on
//       REFERENCE_DIR/input/pressure_profiles.h5 and rewrite REFERENCE_DIR/golden
//       (what `jetgroove regress RUN REFERENCE --update-golden` does after `jetgroove run`).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "cfd/profiles/pressure_profiles.hpp"
#include "common/error.hpp"
#include "coupling/regression.hpp"
#include "coupling_fixture.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace jetgroove;
  try {
    const std::string cmd = argc >= 3 ? argv[1] : "";
    if (cmd == "extract" && argc >= 5) {
      const cfd::ProfileSet in = cfd::read_profiles(argv[2]);
      cfd::ProfileSet out = in;
      out.profiles.clear();
      for (int a = 4; a < argc; ++a) {
        const double s = std::atof(argv[a]);
        for (const cfd::Profile& p : in.profiles)
          if (std::abs(p.standoff - s) <= 1e-9) out.profiles.push_back(p);
      }
      if (out.profiles.size() != std::size_t(argc - 4))
        throw common::ConfigError("extract: not every requested standoff is in the input file");
      cfd::write_profiles(argv[3], out);
      return 0;
    }
    if (cmd == "profiles" && argc == 3) {
      cfd::write_profiles(argv[2], coupling::testing::benchmark_profiles());
      return 0;
    }
    if (cmd == "golden" && argc == 3) {
      const fs::path ref = argv[2];
      const fs::path run = fs::temp_directory_path() / ("jetgroove_golden_run_" + std::to_string(::getpid()));
      fs::remove_all(run);
      coupling::testing::run_coupling_case(ref / "case.yaml", ref / "input/pressure_profiles.h5", run);
      std::fputs(coupling::regress(run, ref, true).text().c_str(), stdout);
      fs::remove_all(run);
      return 0;
    }
    std::fputs("usage: coupling_golden_tool profiles OUT.h5 | extract IN.h5 OUT.h5 S1 [S2 ...] | "
               "golden REFERENCE_DIR\n", stderr);
    return 1;
  } catch (const common::Error& e) {
    std::fprintf(stderr, "coupling_golden_tool: %s: %s\n", e.kind(), e.what());
    return int(e.exit_code());
  }
}
