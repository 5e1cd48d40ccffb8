// libFuzzer target: arbitrary bytes written to a temporary .h5 file and opened with the
// boundary-table reader (JetLoad::open = read_boundary_table + validate). Any exception other
// than IoError, or any crash, is a bug. Seeds are valid tables; libFuzzer mutates their bytes.
#include <H5Cpp.h>

#include <cstddef>
#include <cstdint>

#include "common/error.hpp"
#include "coupling/table/jet_load.hpp"
#include "fuzz_temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = [] {
    H5::Exception::dontPrint();  // HDF5's own error stack print would flood the fuzzer log
    return true;
  }();
  (void)quiet;
  const auto path = jetgroove::fuzz::write_temp_input(data, size, ".h5");
  try {
    const auto load = jetgroove::coupling::JetLoad::open(path);
    (void)load.increment(0.0, load.table().s.front());
  } catch (const jetgroove::common::IoError&) {
  }
  return 0;
}
