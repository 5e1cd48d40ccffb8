// Build-time provenance of the jetgroove executable (cmake/build_info.cmake).
#pragma once

namespace jetgroove::pipelines {

// Hands the generated revision and module fingerprints to common::set_build_info.
void register_build_info();

}  // namespace jetgroove::pipelines
