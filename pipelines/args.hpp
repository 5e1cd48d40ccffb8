// Command-line arguments of one jetgroove command: declared options, positionals, --help.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace jetgroove::pipelines {

struct OptionSpec {
  std::string name;       // without dashes, e.g. "jobs"
  std::string value_name; // "" for a flag, else e.g. "N"
  std::string help;
};

class Args {
public:
  // Parses argv of one command; throws ConfigError on an unknown option or a missing value.
  Args(const std::string& command, const std::vector<std::string>& argv,
       const std::vector<OptionSpec>& options);
  bool flag(const std::string& name) const { return values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  int get_int(const std::string& name, int fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

private:
  std::string command_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

}  // namespace jetgroove::pipelines
