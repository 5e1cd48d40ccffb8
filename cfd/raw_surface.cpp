// OpenFOAM raw surface files: strict parsing with line/column errors.
#include "cfd/raw_surface.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::cfd {
namespace fs = std::filesystem;
using common::cat;
using common::IoError;

int RawSurface::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

struct Token {
  std::string text;
  int col = 0;  // 1-based
};

std::vector<Token> split(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

double parse_number(const Token& t, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(t.text.c_str(), &end);
  if (end == t.text.c_str() || *end != '\0')
    throw IoError(cat(where, ":", t.col, ": expected a number, got \"", t.text, "\""));
  if (!std::isfinite(v)) throw IoError(cat(where, ":", t.col, ": value \"", t.text, "\" is not finite"));
  return v;
}

void parse_header(const std::vector<Token>& t, const std::string& where, RawSurface& s, long& declared) {
  if (t.size() == 4 && t[0].text == "#" && (t[2].text == "FACE_DATA" || t[2].text == "POINT_DATA")) {
    s.field = t[1].text;
    declared = std::strtol(t[3].text.c_str(), nullptr, 10);
    return;
  }
  if (t.size() >= 5 && t[0].text == "#" && t[1].text == "x" && t[2].text == "y" && t[3].text == "z") {
    for (std::size_t i = 1; i < t.size(); ++i) s.columns.push_back(t[i].text);
    return;
  }
  throw IoError(cat(where, ":1: expected an OpenFOAM raw header \"# <field> FACE_DATA <n>\" or \"# x y z <field>\""));
}

}  // namespace

RawSurface read_raw_surface(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError(cat(file.string(), ": cannot open raw surface file"));
  RawSurface s;
  long declared = -1;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = cat(file.string(), ":", n);
    const auto t = split(line);
    if (t.empty()) continue;
    if (t[0].text[0] == '#') {
      parse_header(t, where, s, declared);
      continue;
    }
    if (s.columns.empty()) throw IoError(cat(where, ":1: data before the column header \"# x y z ...\""));
    if (t.size() != s.columns.size())
      throw IoError(cat(where, ":", t.back().col, ": expected ", s.columns.size(), " values (", s.columns.size() - 3,
                        " of field ", s.field, " after x y z), got ", t.size()));
    std::vector<double> row;
    for (const auto& tok : t) row.push_back(parse_number(tok, where));
    s.rows.push_back(std::move(row));
  }
  if (s.columns.empty()) throw IoError(cat(file.string(), ":1: empty file or no \"# x y z ...\" header"));
  if (s.rows.empty()) throw IoError(cat(file.string(), ": no data rows after the header"));
  if (declared >= 0 && declared != static_cast<long>(s.rows.size()))
    throw IoError(cat(file.string(), ": header declares ", declared, " faces but the file has ", s.rows.size(),
                      " rows (truncated?)"));
  return s;
}

double time_of_dir(const fs::directory_entry& e) {
  if (!e.is_directory()) return -1;
  char* end = nullptr;
  const std::string name = e.path().filename().string();
  const double t = std::strtod(name.c_str(), &end);
  return end != name.c_str() && *end == '\0' && t >= 0 ? t : -1;
}

fs::path latest_time_dir(const fs::path& dir) {
  fs::path best;
  double best_t = -1;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (const double t = time_of_dir(e); t > best_t) best_t = t, best = e.path();
  if (best.empty()) throw IoError(cat(dir.string(), ": no time directories (did the solver write any output?)"));
  return best;
}

}  // namespace jetgroove::cfd
