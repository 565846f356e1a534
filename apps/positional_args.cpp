#include "positional_args.hpp"

#include <algorithm>
#include <iomanip>

#include "args.hpp"

namespace bladerow::cli {

PositionalArgs::PositionalArgs(std::string command, std::string usage, std::string summary)
    : command_(std::move(command)), usage_(std::move(usage)), summary_(std::move(summary)) {}

PositionalArgs& PositionalArgs::flag(std::string name, std::string alias, std::string help) {
  items_.push_back({std::move(name), std::move(alias), "", std::move(help), false});
  return *this;
}

PositionalArgs& PositionalArgs::option(std::string name, std::string alias, std::string metavar,
                                       std::string help) {
  items_.push_back({std::move(name), std::move(alias), std::move(metavar), std::move(help), true});
  return *this;
}

PositionalArgs& PositionalArgs::positionals(std::size_t count, std::vector<std::string> names) {
  count_ = count;
  names_ = std::move(names);
  return *this;
}

void PositionalArgs::fail(const std::string& message) const {
  throw UsageError(command_ + ": " + message + " (see '" + command_ + " --help')");
}

const PositionalArgs::Item* PositionalArgs::find(const std::string& name) const {
  for (const Item& i : items_)
    if (i.name == name || (!i.alias.empty() && i.alias == name)) return &i;
  return nullptr;
}

void PositionalArgs::parse(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      help_ = true;
      return;
    }
  bool only_positional = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    if (only_positional || a.empty() || a[0] != '-' || a == "-") {
      positional_.push_back(a);
      continue;
    }
    if (a == "--") {
      only_positional = true;
      continue;
    }
    std::string value;
    bool inline_value = false;
    if (const auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = a.substr(eq + 1);
      a.resize(eq);
      inline_value = true;
    }
    const Item* item = find(a);
    if (item == nullptr) fail("unknown option '" + a + "'");
    if (!item->takes_value) {
      if (inline_value) fail("option " + item->name + " takes no value");
    } else if (!inline_value) {
      if (i + 1 == args.size()) fail("option " + a + " needs a value " + item->metavar);
      value = args[++i];
    }
    if (item->takes_value && value.empty())
      fail("option " + a + " needs a non-empty value " + item->metavar);
    if (!values_.emplace(item->name, value).second) fail("option " + item->name + " given twice");
  }
  if (positional_.size() < count_)
    fail("missing " + names_[std::min(positional_.size(), names_.size() - 1)]);
  if (positional_.size() > count_) fail("unexpected argument '" + positional_[count_] + "'");
}

void PositionalArgs::print_help(std::ostream& out) const {
  out << "usage: " << usage_ << "\n\n" << summary_ << "\n\noptions:\n";
  std::size_t width = 10;
  const auto label = [](const Item& i) {
    std::string s = i.alias.empty() ? i.name : i.alias + ", " + i.name;
    if (i.takes_value) s += " " + i.metavar;
    return s;
  };
  for (const Item& i : items_) width = std::max(width, label(i).size());
  for (const Item& i : items_)
    out << "  " << std::left << std::setw(static_cast<int>(width)) << label(i) << "  " << i.help
        << "\n";
  out << "  " << std::left << std::setw(static_cast<int>(width)) << "-h, --help"
      << "  show this help and exit\n";
}

}  // namespace bladerow::cli
