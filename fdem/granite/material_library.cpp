// Material file schema, loader and cross-field validation (pairs, flaw rows, compositions).
#include "fdem/granite/material_library.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

using common::cat;
using common::ConfigView;
using common::KeySpec;

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

KeySpec joint_row_schema(const std::string& key, const std::string& doc) {
  return KeySpec::map(key, doc,
                      {KeySpec::number("tan_phi", "", "friction coefficient tan(phi)").positive(),
                       KeySpec::number("cohesion", "Pa", "cohesion C").positive(),
                       KeySpec::number("tensile_strength", "Pa", "tensile strength T").positive(),
                       KeySpec::number("g_ic", "N/m", "mode-I fracture energy G_IC").positive(),
                       KeySpec::number("g_iic", "N/m", "mode-II fracture energy G_IIC").positive()});
}

std::vector<KeySpec> solid_keys() {
  return {KeySpec::number("density", "kg/m3", "density rho").positive(),
          KeySpec::number("youngs_modulus", "Pa", "Young's modulus E").positive(),
          KeySpec::number("poisson_ratio", "", "Poisson's ratio nu").min(0.0).max(0.5, true)};
}

SolidRow parse_solid(const ConfigView& v) {
  return {v.number("density"), v.number("youngs_modulus"), v.number("poisson_ratio")};
}

// A row must keep a positive shear strength at the tension cut-off (c > T tan(phi)), the
// condition the joint law needs (validate_joint_props).
JointRow parse_joint_row(const ConfigView& v) {
  JointRow r{v.number("tan_phi"), v.number("cohesion"), v.number("tensile_strength"), v.number("g_ic"),
             v.number("g_iic")};
  if (r.cohesion <= r.tensile_strength * r.tan_phi)
    v.fail("cohesion", cat("cohesion ", r.cohesion, " Pa must exceed tensile_strength x tan_phi = ",
                           r.tensile_strength * r.tan_phi,
                           " Pa (Mohr-Coulomb shear strength at the tension cut-off must stay positive)"));
  return r;
}

// A flaw is a weakened joint: no value of the microcrack row may exceed its parent's.
void check_flaw_weaker(const ConfigView& flaw_view, const JointRow& flaw, const JointRow& parent) {
  const std::pair<const char*, std::pair<double, double>> items[] = {
      {"tan_phi", {flaw.tan_phi, parent.tan_phi}},
      {"cohesion", {flaw.cohesion, parent.cohesion}},
      {"tensile_strength", {flaw.tensile_strength, parent.tensile_strength}},
      {"g_ic", {flaw.g_ic, parent.g_ic}},
      {"g_iic", {flaw.g_iic, parent.g_iic}}};
  for (const auto& [key, vals] : items)
    if (vals.first > vals.second)
      flaw_view.fail(key, cat("a microcrack (flaw) row must not be stronger than its parent row: ", vals.first,
                              " > parent ", vals.second, " (SI units)"));
}

void parse_mineral_rows(const ConfigView& root, MaterialLibrary& lib) {
  for (const auto& m : root.maps("minerals")) {
    MineralRow row;
    row.name = m.string("name");
    if (lib.mineral_index(row.name) >= 0) m.fail("name", cat("mineral \"", row.name, "\" is given twice"));
    row.solid = parse_solid(m);
    row.joint = parse_joint_row(m.map("joint"));
    row.microcrack = parse_joint_row(m.map("microcrack"));
    check_flaw_weaker(m.map("microcrack"), row.microcrack, row.joint);
    lib.minerals.push_back(row);
  }
}

void parse_pair_rows(const ConfigView& root, MaterialLibrary& lib) {
  std::vector<std::string> names;
  for (const auto& m : lib.minerals) names.push_back(m.name);
  for (const auto& p : root.maps("pairs")) {
    const auto& two = p.strings("minerals");
    int idx[2];
    for (int k = 0; k < 2; ++k) {
      idx[k] = lib.mineral_index(two[k]);
      if (idx[k] < 0) {
        const std::string near = common::closest_match(two[k], names);
        p.fail("minerals", cat("unknown mineral \"", two[k], "\" (minerals of this file: ", join(names), ")", near.empty() ? "" : cat("; did you mean \"", near, "\"?")));
      }
    }
    if (idx[0] == idx[1] && lib.same_mineral == SameMineralBoundary::MineralRow)
      p.fail("minerals", cat("same-mineral pair [", two[0], ", ", two[1],
                             "] given, but same_mineral_boundary is mineral_row (use pair_row to give it)"));
    if (lib.pair(idx[0], idx[1]))
      p.fail("minerals", cat("pair [", two[0], ", ", two[1], "] is given twice (order does not matter)"));
    PairRow row{std::min(idx[0], idx[1]), std::max(idx[0], idx[1]), parse_joint_row(p.map("joint")),
                parse_joint_row(p.map("microcrack"))};
    check_flaw_weaker(p.map("microcrack"), row.microcrack, row.joint);
    lib.pairs.push_back(row);
  }
}

// Every pair of minerals needs a row (same-mineral ones only with pair_row).
void check_pairs_complete(const ConfigView& root, const MaterialLibrary& lib) {
  const int n = static_cast<int>(lib.minerals.size());
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      if (a == b && lib.same_mineral == SameMineralBoundary::MineralRow) continue;
      if (!lib.pair(a, b))
        root.fail("pairs", cat("missing grain-boundary row for the pair [", lib.minerals[a].name, ", ",
                               lib.minerals[b].name, "]", a == b ? " (required by same_mineral_boundary: pair_row)" : ""));
    }
}

}  // namespace

int MaterialLibrary::mineral_index(const std::string& name) const {
  for (size_t i = 0; i < minerals.size(); ++i)
    if (minerals[i].name == name) return static_cast<int>(i);
  return -1;
}

const PairRow* MaterialLibrary::pair(int a, int b) const {
  const int lo = std::min(a, b), hi = std::max(a, b);
  for (const auto& p : pairs)
    if (p.a == lo && p.b == hi) return &p;
  return nullptr;
}

KeySpec composition_schema(const std::string& key, const std::string& doc) {
  return KeySpec::map_list(
             key, doc,
             {KeySpec::string("mineral", "mineral name (a `minerals` entry of the material file)"),
              KeySpec::number("fraction", "", "volume fraction of the mineral").min(0.0, true).max(1.0),
              KeySpec::number("mean_size", "m", "mean equivalent-sphere grain diameter").positive(),
              KeySpec::number("min_size", "m", "smallest grain diameter of the size distribution").positive(),
              KeySpec::number("max_size", "m", "largest grain diameter of the size distribution").positive()})
      .at_least(1);
}

KeySpec material_library_schema() {
  KeySpec mineral = KeySpec::map_list(
      "minerals", "crystal rows: rho, E, nu for the tetrahedra, joint rows for joints inside a crystal", [] {
        std::vector<KeySpec> k{KeySpec::string("name", "mineral name, e.g. quartz")};
        for (auto& s : solid_keys()) k.push_back(s);
        k.push_back(joint_row_schema("joint", "joints inside one crystal"));
        k.push_back(joint_row_schema("microcrack", "joints inside one crystal made flaws (defects)"));
        return k;
      }());
  const KeySpec pair = KeySpec::map_list(
      "pairs", "grain-boundary rows between two minerals (either order)",
      {KeySpec::string_list("minerals", "the two minerals, e.g. [quartz, feldspar]").length(2),
       joint_row_schema("joint", "grain boundary between the two minerals"),
       joint_row_schema("microcrack", "that boundary made a flaw")});
  KeySpec macro = KeySpec::map("macro", "homogeneous surround (Macro) and micro/macro interface joints", solid_keys());
  macro.add(joint_row_schema("joint", "Macro joints and micro/macro interface joints"));
  return KeySpec::map(
      "", "rock material library",
      {KeySpec::string("rock", "name of the rock"),
       KeySpec::choice("same_mineral_boundary", {"mineral_row", "pair_row"},
                       "row of a boundary between two grains of one mineral: the mineral's own row, "
                       "or an explicit [m, m] entry under pairs"),
       mineral.at_least(1), pair, macro,
       composition_schema("composition", "default composition of the rock (volume fractions, grain sizes)")});
}

std::vector<MineralShare> parse_composition(const std::vector<ConfigView>& items, const ConfigView& parent,
                                            const std::string& key, const MaterialLibrary& lib) {
  std::vector<MineralShare> out;
  double sum = 0.0;
  for (const auto& c : items) {
    MineralShare s{lib.mineral_index(c.string("mineral")), c.number("fraction"), c.number("mean_size"),
                   c.number("min_size"), c.number("max_size")};
    if (s.mineral < 0) c.fail("mineral", cat("unknown mineral \"", c.string("mineral"), "\" (not in ", lib.file, ")"));
    for (const auto& o : out)
      if (o.mineral == s.mineral) c.fail("mineral", cat("mineral \"", c.string("mineral"), "\" is given twice"));
    if (!(s.min_size <= s.mean_size && s.mean_size <= s.max_size) ||
        (s.min_size < s.max_size && !(s.min_size < s.mean_size && s.mean_size < s.max_size)))
      c.fail("mean_size", cat("expected min_size < mean_size < max_size (or all three equal), got ",
                              s.min_size, " / ", s.mean_size, " / ", s.max_size, " m"));
    sum += s.fraction;
    out.push_back(s);
  }
  if (std::abs(sum - 1.0) > 1e-6) parent.fail(key, cat("volume fractions must sum to 1, they sum to ", sum));
  return out;
}

MaterialLibrary parse_material_library(const std::string& text, const std::string& file_name) {
  const auto cfg = common::Config::parse(text, file_name, material_library_schema());
  const ConfigView root = cfg.root();
  MaterialLibrary lib;
  lib.file = file_name;
  lib.rock = root.string("rock");
  lib.same_mineral = root.string("same_mineral_boundary") == "pair_row" ? SameMineralBoundary::PairRow
                                                                        : SameMineralBoundary::MineralRow;
  parse_mineral_rows(root, lib);
  parse_pair_rows(root, lib);
  check_pairs_complete(root, lib);
  const ConfigView macro = root.map("macro");
  lib.macro_solid = parse_solid(macro);
  lib.macro_joint = parse_joint_row(macro.map("joint"));
  lib.composition = parse_composition(root.maps("composition"), root, "composition", lib);
  return lib;
}

MaterialLibrary load_material_library(const std::filesystem::path& file) {
  std::string text;
  try {
    text = common::read_file(file);
  } catch (const common::IoError& e) {
    throw common::ConfigError(cat(e.what(), " (material library)"));
  }
  return parse_material_library(text, file.string());
}

JointProps to_joint_props(const JointRow& row, double youngs_modulus, double normal_penalty_factor,
                          double tangential_penalty_factor) {
  JointProps p{row.tensile_strength, row.cohesion, row.tan_phi, row.g_ic, row.g_iic,
               normal_penalty_factor * youngs_modulus, tangential_penalty_factor * youngs_modulus};
  validate_joint_props(p, "granite joint row");
  return p;
}

}  // namespace jetgroove::fdem
