#include "util/flags.h"

#include "util/text.h"

#include <algorithm>
#include <string_view>

namespace swarm::util {

std::string Flags::whole_number(const std::string& name, uint64_t fallback, uint64_t min, uint64_t max, uint64_t* out,
                                const std::string& unit) const {
  if (!has(name)) {
    *out = fallback;
    return "";
  }
  const std::string& given = values_.at(name);
  uint64_t v = 0;
  if (parse_u64(given, &v) && v >= min && v <= max) {
    *out = v;
    return "";
  }
  return "--" + name + " must be a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "]" + unit +
         ", got '" + given + "'";
}

Flags::Flags(std::vector<std::string> value_flags, std::vector<std::string> bool_flags)
    : value_flags_(std::move(value_flags)), bool_flags_(std::move(bool_flags)) {
  bool_flags_.push_back("help");
}

std::string Flags::parse(int argc, const char* const* argv) {
  auto known = [](const std::vector<std::string>& v, const std::string& n) {
    return std::find(v.begin(), v.end(), n) != v.end();
  };
  for (int i = 1; i < argc; ++i) {
    // (Built in one go: assigning a literal later trips GCC 12's -Wrestrict.)
    const std::string arg = std::string_view(argv[i]) == "-h" ? std::string("--help")
                                                              : std::string(argv[i]);
    if (arg.rfind("--", 0) != 0) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::string value;
    bool has_value = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    if (known(bool_flags_, name)) {
      if (has_value) return "--" + name + " takes no value";
      values_.insert_or_assign(name, std::string(1, '1'));
    } else if (known(value_flags_, name)) {
      if (!has_value) {
        if (i + 1 >= argc) return "--" + name + " needs a value";
        value = argv[++i];
      }
      values_[name] = value;
    } else {
      return "unknown flag --" + name + " (see --help)";
    }
  }
  return "";
}

std::string Flags::get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

}  // namespace swarm::util
