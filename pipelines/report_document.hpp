// A small document model rendered twice: Markdown (images by relative path) and a
// self-contained HTML page (images embedded as base64 data URIs).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace jetgroove::pipelines {

class ReportDocument {
public:
  explicit ReportDocument(std::string title) : title_(std::move(title)) {}
  void heading(const std::string& text, int level = 2);
  void paragraph(const std::string& text);
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  // A PNG that must exist; the Markdown refers to it relative to the report directory.
  void image(const std::filesystem::path& png, const std::string& caption);

  std::string markdown(const std::filesystem::path& report_dir) const;
  std::string html() const;

private:
  struct Block {
    enum Kind { Heading, Paragraph, Table, Image } kind;
    int level = 0;
    std::string text;
    std::vector<std::vector<std::string>> cells;  // Table: first row is the header
    std::filesystem::path png;
  };
  std::string title_;
  std::vector<Block> blocks_;
};

std::string base64(const std::string& bytes);

}  // namespace jetgroove::pipelines
