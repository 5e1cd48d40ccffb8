// Markdown and HTML rendering of a ReportDocument.
#include "pipelines/report_document.hpp"

#include <sstream>

#include "common/files.hpp"

namespace jetgroove::pipelines {

namespace fs = std::filesystem;

void ReportDocument::heading(const std::string& t, int level) { blocks_.push_back({Block::Heading, level, t, {}, {}}); }
void ReportDocument::paragraph(const std::string& t) { blocks_.push_back({Block::Paragraph, 0, t, {}, {}}); }
void ReportDocument::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  Block b{Block::Table, 0, "", {header}, {}};
  b.cells.insert(b.cells.end(), rows.begin(), rows.end());
  blocks_.push_back(b);
}
void ReportDocument::image(const fs::path& png, const std::string& caption) {
  blocks_.push_back({Block::Image, 0, caption, {}, png});
}

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    const unsigned b0 = static_cast<unsigned char>(in[i]);
    const unsigned b1 = i + 1 < in.size() ? static_cast<unsigned char>(in[i + 1]) : 0;
    const unsigned b2 = i + 2 < in.size() ? static_cast<unsigned char>(in[i + 2]) : 0;
    const unsigned v = b0 << 16 | b1 << 8 | b2;
    out += t[v >> 18 & 63];
    out += t[v >> 12 & 63];
    out += i + 1 < in.size() ? t[v >> 6 & 63] : '=';
    out += i + 2 < in.size() ? t[v & 63] : '=';
  }
  return out;
}

namespace {
std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}
}  // namespace

std::string ReportDocument::markdown(const fs::path& dir) const {
  std::ostringstream os;
  os << "# " << title_ << "\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::Heading: os << "\n" << std::string(b.level, '#') << " " << b.text << "\n"; break;
      case Block::Paragraph: os << "\n" << b.text << "\n"; break;
      case Block::Table:
        os << "\n";
        for (size_t r = 0; r < b.cells.size(); ++r) {
          os << "|";
          for (const auto& c : b.cells[r]) os << " " << c << " |";
          os << "\n";
          if (r == 0) {
            os << "|";
            for (size_t k = 0; k < b.cells[0].size(); ++k) os << "---|";
            os << "\n";
          }
        }
        break;
      case Block::Image:
        os << "\n![" << b.text << "](" << fs::relative(b.png, dir).string() << ")\n\n*" << b.text << "*\n";
        break;
    }
  }
  return os.str();
}

std::string ReportDocument::html() const {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escape(title_)
     << "</title>\n<style>body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;color:#222}"
        "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:.25em .6em;text-align:left}"
        "th{background:#eee}figure{margin:1em 0}img{max-width:100%}figcaption{font-style:italic;color:#555}"
        "</style></head><body>\n<h1>" << escape(title_) << "</h1>\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::Heading: os << "<h" << b.level << ">" << escape(b.text) << "</h" << b.level << ">\n"; break;
      case Block::Paragraph: os << "<p>" << escape(b.text) << "</p>\n"; break;
      case Block::Table:
        os << "<table>\n";
        for (size_t r = 0; r < b.cells.size(); ++r) {
          os << "<tr>";
          for (const auto& c : b.cells[r]) os << (r ? "<td>" : "<th>") << escape(c) << (r ? "</td>" : "</th>");
          os << "</tr>\n";
        }
        os << "</table>\n";
        break;
      case Block::Image:
        os << "<figure><img alt=\"" << escape(b.text) << "\" src=\"data:image/png;base64,"
           << base64(common::read_file(b.png)) << "\"><figcaption>" << escape(b.text) << "</figcaption></figure>\n";
        break;
    }
  }
  os << "</body></html>\n";
  return os.str();
}

}  // namespace jetgroove::pipelines
