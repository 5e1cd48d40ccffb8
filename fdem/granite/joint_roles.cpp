// Joint roles, property rows, tet materials and the Defect Intensity algorithm.
#include "fdem/granite/joint_roles.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"
#include "fdem/granite/seeded_random.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {
constexpr uint64_t kStreamDefects = 3;  // SeededRandom stream of the defect algorithm
}

const char* joint_role_name(JointRole role) {
  switch (role) {
    case JointRole::IntraGrain: return "intra_grain";
    case JointRole::GrainBoundary: return "grain_boundary";
    case JointRole::SameMineralBoundary: return "same_mineral_boundary";
    case JointRole::Interface: return "interface";
    case JointRole::Macro: return "macro";
  }
  return "?";
}

JointRowTable build_joint_rows(const MaterialLibrary& lib) {
  JointRowTable t;
  const int32_t m = static_cast<int32_t>(lib.minerals.size());
  for (const auto& row : lib.minerals) {
    t.rows.push_back(row.joint);
    t.names.push_back(row.name);
    t.flaw_row.push_back(static_cast<int32_t>(t.flaw_row.size()) + m);
  }
  for (const auto& row : lib.minerals) {
    t.rows.push_back(row.microcrack);
    t.names.push_back(row.name + " (microcrack)");
    t.flaw_row.push_back(-1);
  }
  for (const auto& p : lib.pairs) {
    const std::string name = lib.minerals[p.a].name + "-" + lib.minerals[p.b].name;
    const int32_t r = static_cast<int32_t>(t.rows.size());
    t.rows.push_back(p.joint);
    t.rows.push_back(p.microcrack);
    t.names.push_back(name);
    t.names.push_back(name + " (microcrack)");
    t.flaw_row.push_back(r + 1);
    t.flaw_row.push_back(-1);
  }
  t.macro_row = static_cast<int32_t>(t.rows.size());
  t.rows.push_back(lib.macro_joint);
  t.names.push_back("macro");
  t.flaw_row.push_back(-1);
  return t;
}

namespace {

int32_t pair_row(const MaterialLibrary& lib, int a, int b) {
  const PairRow* p = lib.pair(a, b);
  if (!p)
    throw common::InternalError(cat("granite: no pair row for minerals ", a, ", ", b, " (the loader checks this)"));
  return static_cast<int32_t>(2 * lib.minerals.size() + 2 * (p - lib.pairs.data()));
}

// Role and row of a joint between grains ga, gb (-1 = Macro).
std::pair<JointRole, int32_t> role_of(const MaterialLibrary& lib, const JointRowTable& table, int32_t ga,
                                      int32_t gb, const std::vector<int32_t>& grain_mineral) {
  if (ga < 0 && gb < 0) return {JointRole::Macro, table.macro_row};
  if (ga < 0 || gb < 0) return {JointRole::Interface, table.macro_row};
  const int ma = grain_mineral[ga], mb = grain_mineral[gb];
  if (ga == gb) return {JointRole::IntraGrain, ma};
  if (ma != mb) return {JointRole::GrainBoundary, pair_row(lib, ma, mb)};
  return {JointRole::SameMineralBoundary,
          lib.same_mineral == SameMineralBoundary::MineralRow ? ma : pair_row(lib, ma, ma)};
}

}  // namespace

JointAssignment assign_joint_roles(const MaterialLibrary& lib, const JointRowTable& table,
                                   const std::vector<int32_t>& tet_grain, const std::vector<int32_t>& grain_mineral,
                                   const std::vector<int32_t>& joint_tets) {
  const size_t nj = joint_tets.size() / 2;
  const int32_t nt = static_cast<int32_t>(tet_grain.size());
  const int32_t ng = static_cast<int32_t>(grain_mineral.size());
  const int32_t nm = static_cast<int32_t>(lib.minerals.size());
  for (int32_t m : grain_mineral)
    if (m < 0 || m >= nm) throw common::InternalError(cat("granite: grain mineral ", m, " outside [0, ", nm, ")"));
  JointAssignment out;
  out.role.resize(nj);
  out.row.resize(nj);
  out.flaw.assign(nj, 0);
  for (size_t j = 0; j < nj; ++j) {
    const int32_t ta = joint_tets[2 * j], tb = joint_tets[2 * j + 1];
    if (ta < 0 || ta >= nt || tb < 0 || tb >= nt)
      throw common::InternalError(cat("granite: joint ", j, " refers to tet ", ta, "/", tb, " of ", nt));
    const int32_t ga = tet_grain[ta], gb = tet_grain[tb];
    if (ga >= ng || gb >= ng) throw common::InternalError(cat("granite: joint ", j, " refers to grain >= ", ng));
    const auto [role, row] = role_of(lib, table, ga, gb, grain_mineral);
    out.role[j] = static_cast<uint8_t>(role);
    out.row[j] = row;
  }
  return out;
}

TetMaterials assign_tet_materials(const MaterialLibrary& lib, const std::vector<int32_t>& tet_grain,
                                  const std::vector<int32_t>& grain_mineral) {
  TetMaterials out;
  const size_t nt = tet_grain.size();
  out.mineral.resize(nt);
  out.density.resize(nt);
  out.youngs_modulus.resize(nt);
  out.poisson_ratio.resize(nt);
  for (size_t t = 0; t < nt; ++t) {
    const int32_t g = tet_grain[t];
    if (g >= static_cast<int32_t>(grain_mineral.size()))
      throw common::InternalError(cat("granite: tet ", t, " has grain ", g, " of ", grain_mineral.size()));
    out.mineral[t] = g < 0 ? -1 : grain_mineral[g];
    const SolidRow& s = g < 0 ? lib.macro_solid : lib.minerals[out.mineral[t]].solid;
    out.density[t] = s.density;
    out.youngs_modulus[t] = s.youngs_modulus;
    out.poisson_ratio[t] = s.poisson_ratio;
  }
  return out;
}

DefectReport assign_defects(double di, uint64_t seed, const JointRowTable& table, JointAssignment& joints) {
  if (!(di >= 0.0 && di <= 1.0)) throw common::ConfigError(cat("granite: defect intensity must be in [0, 1], got ", di));
  std::vector<int64_t> cand;
  for (size_t j = 0; j < joints.role.size(); ++j) {
    if (joints.flaw[j]) {  // undo an earlier call: back to the parent row
      for (size_t r = 0; r < table.flaw_row.size(); ++r)
        if (table.flaw_row[r] == joints.row[j]) joints.row[j] = static_cast<int32_t>(r);
      joints.flaw[j] = 0;
    }
    if (is_microstructure_role(static_cast<JointRole>(joints.role[j]))) cand.push_back(static_cast<int64_t>(j));
  }
  DefectReport rep;
  rep.requested = di;
  rep.joints = static_cast<int64_t>(cand.size());
  rep.flaws = std::llround(di * static_cast<double>(cand.size()));
  SeededRandom rng(seed, kStreamDefects);
  for (int64_t i = 0; i < rep.flaws; ++i) {  // partial Fisher-Yates: cand[0..flaws) is the chosen set
    const int64_t k = i + static_cast<int64_t>(rng.below(static_cast<uint64_t>(rep.joints - i)));
    std::swap(cand[i], cand[k]);
    const int64_t j = cand[i];
    const int32_t fr = table.flaw_row[joints.row[j]];
    if (fr < 0) throw common::InternalError(cat("granite: row ", table.names[joints.row[j]], " has no flaw row"));
    joints.row[j] = fr;
    joints.flaw[j] = 1;
  }
  for (size_t j = 0; j < joints.role.size(); ++j) {
    auto& s = rep.by_role[joints.role[j]];
    if (!is_microstructure_role(static_cast<JointRole>(joints.role[j]))) continue;
    ++s.joints;
    s.flaws += joints.flaw[j];
  }
  for (auto& s : rep.by_role) s.fraction = s.joints ? double(s.flaws) / double(s.joints) : 0.0;
  rep.realised = rep.joints ? double(rep.flaws) / double(rep.joints) : 0.0;
  return rep;
}

}  // namespace jetgroove::fdem
