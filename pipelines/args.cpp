// Parsing of "--name value", "--name=value" and flags against declared options.
#include "pipelines/args.hpp"

#include <charconv>

#include "common/config.hpp"
#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::pipelines {

using common::cat;

Args::Args(const std::string& command, const std::vector<std::string>& argv,
           const std::vector<OptionSpec>& options)
    : command_(command) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec* spec = nullptr;
    std::vector<std::string> names;
    for (const auto& o : options) {
      names.push_back(o.name);
      if (o.name == name) spec = &o;
    }
    if (!spec) {
      const std::string near = common::closest_match(name, names);
      throw common::ConfigError(cat("jetgroove ", command, ": unknown option --", name,
                                    near.empty() ? "" : cat(" (did you mean --", near, "?)"),
                                    "; see 'jetgroove ", command, " --help'"));
    }
    if (!spec->value_name.empty() && eq == std::string::npos) {
      if (i + 1 >= argv.size())
        throw common::ConfigError(cat("jetgroove ", command, ": option --", name, " needs a value ",
                                      spec->value_name));
      value = argv[++i];
    }
    values_[name] = value;
  }
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

int Args::get_int(const std::string& name, int fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  int v = 0;
  auto r = std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
  if (r.ec != std::errc() || r.ptr != it->second.data() + it->second.size() || v < 1)
    throw common::ConfigError(cat("jetgroove ", command_, ": --", name, " expects a positive integer, got \"",
                                  it->second, "\""));
  return v;
}

}  // namespace jetgroove::pipelines
