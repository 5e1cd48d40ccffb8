// Stable time step (PHYSICS.md section 3): the report's two element terms, read dimensionally,
// and the joint penalty term, times a safety factor; names the limiting term for the log.
#pragma once
#include <string>

#include "fdem/model.hpp"

namespace jetgroove::fdem {

struct TimeStepEstimate {
  double wave = 0.0;   // min over tets (h/10) sqrt(rho/E) [s], h mean edge length
  double mass = 0.0;   // min over tets (1/10) sqrt(m_e / k_e), m_e = rho V, k_e = E h [s]
  double joint = 0.0;  // min over joints (h/10) sqrt(rho / max(p_n, p_t)) [s] (inf: no joints)
  double safety = 1.0; // safety factor [-]
  double dt = 0.0;     // safety * min(wave, mass, joint) [s]
  std::string limiting;  // "element wave", "element mass" or "joint penalty"
  std::string describe() const;
};

TimeStepEstimate estimate_time_step(const Model& m, double safety_factor);

}  // namespace jetgroove::fdem
