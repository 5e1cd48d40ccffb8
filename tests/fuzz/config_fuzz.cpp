// libFuzzer target: arbitrary bytes as a case file through the config layer and the case schema.
// Any exception other than ConfigError, or any crash, is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "pipelines/case_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const jetgroove::common::KeySpec schema = jetgroove::pipelines::case_schema();
  try {
    const auto cfg = jetgroove::common::Config::parse(std::string(reinterpret_cast<const char*>(data), size),
                                                      "fuzz.yaml", schema);
    (void)cfg.resolved_yaml();
  } catch (const jetgroove::common::ConfigError&) {
  }
  return 0;
}
