// Setup-time checks of joint materials (the per-step kernel is inline in joint_element.hpp).
#include "fdem/joints/joint_element.hpp"

#include <sstream>

#include "common/error.hpp"

namespace jetgroove::fdem {

namespace {
void require_positive(double v, const char* name, const char* unit, const std::string& where) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream os;
    os << where << ": joint " << name << ": expected a positive number [" << unit << "], got "
       << v;
    throw common::ConfigError(os.str());
  }
}
}  // namespace

void validate_joint_props(const JointProps& p, const std::string& where) {
  require_positive(p.tensile_strength, "tensile_strength", "Pa", where);
  require_positive(p.cohesion, "cohesion", "Pa", where);
  require_positive(p.tan_phi, "tan_phi", "-", where);
  require_positive(p.g_ic, "g_ic", "N/m", where);
  require_positive(p.g_iic, "g_iic", "N/m", where);
  require_positive(p.normal_penalty, "normal_penalty", "Pa", where);
  require_positive(p.tangential_penalty, "tangential_penalty", "Pa", where);
  if (p.cohesion <= p.tensile_strength * p.tan_phi) {
    std::ostringstream os;
    os << where << ": joint cohesion " << p.cohesion << " Pa must exceed tensile_strength x "
       << "tan_phi = " << p.tensile_strength * p.tan_phi
       << " Pa (the Mohr-Coulomb shear strength at the tension cut-off must stay positive)";
    throw common::ConfigError(os.str());
  }
}

double joint_critical_length(const JointProps& p, double sigma_n_min) {
  // Opening: need 2 G_IC / T > T h / p_n; slip: 2 G_IIC / f_s > f_s h / p_t.
  const double h_open = 2.0 * p.g_ic * p.normal_penalty / (p.tensile_strength * p.tensile_strength);
  const double fs = p.cohesion - std::min(sigma_n_min, 0.0) * p.tan_phi;
  const double h_slip = 2.0 * p.g_iic * p.tangential_penalty / (fs * fs);
  return std::min(h_open, h_slip);
}

}  // namespace jetgroove::fdem
