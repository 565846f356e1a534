#include "args.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <optional>
#include <utility>

namespace bladerow::cli {
namespace {

// strtod/strtol skip leading blanks and accept an empty string as "0 characters read";
// a value must be the number and nothing else.
bool starts_like_number(const std::string& s) {
  return !s.empty() && !std::isspace(static_cast<unsigned char>(s.front()));
}

}  // namespace

ArgParser::ArgParser(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

ArgParser& ArgParser::option(std::string name, std::string metavar, std::string help,
                             bool required) {
  options_.push_back({std::move(name), std::move(metavar), std::move(help), required});
  return *this;
}

const ArgParser::Option* ArgParser::find(const std::string& name) const {
  for (const Option& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

void ArgParser::fail(const std::string& message) const {
  throw UsageError(command_ + ": " + message + " (see '" + command_ + " --help')");
}

void ArgParser::parse(const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      help_requested_ = true;
      return;
    }
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string name = args[i];
    std::optional<std::string> value;
    if (const std::size_t eq = name.find('=');
        name.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
    }
    const Option* opt = find(name);
    if (opt == nullptr) {
      if (name.rfind("-", 0) == 0) fail("unknown option '" + name + "'");
      fail("unexpected argument '" + name + "'");
    }
    if (!value) {
      if (i + 1 == args.size()) fail("option " + name + " needs a value " + opt->metavar);
      value = args[++i];
    }
    if (!values_.emplace(name, *value).second) fail("option " + name + " given twice");
  }
}

const std::string& ArgParser::text(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) {
    const Option* opt = find(name);
    fail("missing option " + name + (opt ? " " + opt->metavar : std::string()));
  }
  return it->second;
}

void ArgParser::require(bool ok, const std::string& name, const std::string& why) const {
  if (!ok) fail("invalid value '" + text(name) + "' for " + name + ": " + why);
}

double ArgParser::real(const std::string& name) const {
  const std::string& s = text(name);
  const bool starts_ok = starts_like_number(s);
  char* end = nullptr;
  const double v = starts_ok ? std::strtod(s.c_str(), &end) : 0.0;
  require(starts_ok && end == s.c_str() + s.size(), name, "not a number");
  require(std::isfinite(v), name, "must be a finite number");  // nan, inf, overflow (1e999)
  return v;
}

long ArgParser::integer(const std::string& name, long lo, long hi) const {
  const std::string& s = text(name);
  const bool starts_ok = starts_like_number(s);
  char* end = nullptr;
  errno = 0;
  const long v = starts_ok ? std::strtol(s.c_str(), &end, 10) : 0;
  require(starts_ok && end == s.c_str() + s.size() && errno != ERANGE, name, "not an integer");
  require(lo <= v && v <= hi, name,
          "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

void ArgParser::print_help(std::ostream& out) const {
  out << "usage: " << command_;
  for (const Option& o : options_) {
    const std::string item = o.name + " " + o.metavar;
    out << " " << (o.required ? item : "[" + item + "]");
  }
  out << "\n\n" << summary_ << "\n\noptions:\n";
  std::size_t width = std::string("--help").size();
  for (const Option& o : options_) width = std::max(width, o.name.size() + 1 + o.metavar.size());
  for (const Option& o : options_)
    out << "  " << std::left << std::setw(static_cast<int>(width)) << (o.name + " " + o.metavar)
        << "  " << o.help << "\n";
  out << "  " << std::left << std::setw(static_cast<int>(width)) << "--help"
      << "  show this help and exit\n";
}

}  // namespace bladerow::cli
