// libFuzzer target: arbitrary bytes as an imported profile file through the CSV and the
// OpenFOAM raw readers (the first byte picks the reader so one corpus covers both) and the
// profile validation that `jetgroove cfd import` applies. Any exception other than IoError /
// ConfigError, or any crash, is a bug.
#include <cstddef>
#include <cstdint>

#include "cfd/profile_import.hpp"
#include "common/error.hpp"
#include "fuzz_temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  // Water at 10 MPa back pressure through a 1 mm nozzle: a valid setting so that only the file varies.
  jetgroove::common::NozzleSetting nozzle;
  nozzle.diameter = 1e-3;
  nozzle.bore_length = 3e-3;
  nozzle.chamber_pressure = 110e6;
  nozzle.back_pressure = 10e6;
  nozzle.density = 1000.0;
  nozzle.viscosity = 1e-3;
  const char* ext = (data[0] & 1) ? ".raw" : ".csv";
  const auto path = jetgroove::fuzz::write_temp_input(data + 1, size - 1, ext);
  try {
    const auto set = jetgroove::cfd::read_profile_file(path, nozzle);
    (void)set;
  } catch (const jetgroove::common::IoError&) {
  } catch (const jetgroove::common::ConfigError&) {
  }
  return 0;
}
