// The `fracture:` case block (contact, wetted surface, fragment removal, crater metrics): its
// key declarations (fracture_schema) and the plain settings struct it converts into
// (parse_fracture_settings). Units SI, as declared per key.
#pragma once
#include <array>
#include <optional>

#include "common/config.hpp"
#include "fdem/fracture/removal_policy.hpp"

namespace jetgroove::fdem {

struct FractureSettings {
  // Contact penalties as multiples of the Young's modulus of the tets, like the joints':
  // p [Pa] = factor * E. The face-face contact stiffness per area is ~8-10 p_n / h, so the
  // normal default 1 matches the joints' default 10 E / h (and does not limit the step).
  double normal_penalty_factor = 1.0;       // p_n / E [-]
  double tangential_penalty_factor = 10.0;  // p_t / E [-]
  std::optional<double> friction;           // mu [-]; absent = the joints' tan(phi)
  double normal_damping = 0.0;              // contact viscous normal damping c [Pa s/m]
  double buffer_factor = 0.1;               // Verlet buffer / mean tet edge length [-]
  double aperture_threshold = 0.0;          // wettable crack opening [m] (0 = any broken joint)
  // Share of the jet's increment above the still pressure that loads wetted crack faces (faces
  // of broken joints whose partner tet is present); crater faces (the top, void walls) carry
  // the full jet. 1 = the jet pressure enters connected cracks undiminished. [-]
  double crack_pressure_factor = 1.0;
  // Finite crack filling (docs/fdem.md, wetted surface): a broken joint the water reaches
  // fills at the Poiseuille rate w^2 dp / (12 mu L^2) per second (w the larger of fill_aperture
  // and its opening, dp the jet's increment at it, L its tets' size) and is wetted when full
  // (with the defaults of fill_length and fill_width below).
  double fill_aperture = 0.0;    // hydraulic aperture of a closed crack [m] (0 = cracks fill at once)
  double fill_viscosity = 1.0e-3;  // mu of the water [Pa s]
  // fill_length: false = `hop`, each crack joint fills from the one before in 12 mu L^2 / (w^2
  // dp), so the front moves at w^2 dp / (12 mu L), a mesh-dependent speed; true = `distance`, a
  // Poiseuille front fed from the crater faces crosses each joint's span of distances, so a
  // crack X deep fills in 6 mu X^2 / (w^2 dp) at any element size (docs/fdem.md).
  bool fill_by_distance = false;
  // fill_width: false = `opening`, the slot's aperture is the larger of fill_aperture and the
  // joint's current opening; true = `fixed`, it is fill_aperture whatever the opening.
  bool fill_width_fixed = false;
  double still_pressure = 0.0;  // Pb [Pa]: set by the fdem stage from the boundary table, not a key
  RemovalSettings removal;                  // policy, region box [m], displacement limit [m]
  int removal_interval = 100;               // steps between fragment refreshes [-]
  int profile_bins = 40;                    // bins of the crater depth profile [-]
  // fdem.contact.candidates (set by parse_fdem_settings): false = `free_faces` (tets with a
  // free face take part in contact detection), true = `all` (every fracturable tet not removed).
  bool all_contact_candidates = false;
  // fdem.contact.skip_apart (set by parse_fdem_settings): ContactForces::set_skip_apart.
  bool skip_apart_contacts = true;
};

common::KeySpec fracture_schema();
// Converts a validated `fracture` block; cross-field problems throw a located ConfigError.
FractureSettings parse_fracture_settings(const common::ConfigView& fracture);

}  // namespace jetgroove::fdem
