// bladerow validate CASE.toml: reads and checks a case file without running it.
#include <iostream>

#include "case_reader.hpp"
#include "command.hpp"
#include "positional_args.hpp"

namespace bladerow::cli {

int run_validate(const std::vector<std::string>& args, std::ostream& out) {
  PositionalArgs p(
      "bladerow validate", "bladerow validate CASE.toml",
      "Checks a case file (docs/app.md) without running it: every field's type and\n"
      "range, unknown keys, required fields, and the rows the library will build.\n"
      "Prints one line per problem as FILE:LINE: FIELD: what is wrong, exit status 2;\n"
      "or a summary of the runs and analyses, exit status 0.");
  p.positionals(1, {"CASE.toml"});
  p.parse(args);
  if (p.help_requested()) {
    p.print_help(out);
    return kExitOk;
  }
  const Case c = read_case(p.positional().front());
  out << p.positional().front() << ": valid";
  if (!c.title.empty()) out << " (" << c.title << ")";
  out << "\n";
  for (const RunSpec& run : c.runs) {
    out << "  " << (run.name.empty() ? std::string("case") : "variant " + run.name)
        << ": N = " << run.blades << ", " << ToString(run.dof) << ", " << run.mistuning.size()
        << " mistuning(s)";
    if (run.theory == AeroTheory::Subsonic) out << ", subsonic M = " << run.mach;
    out << "; analyses:";
    if (run.modes) out << " modes";
    if (run.rootlocus) out << " rootlocus";
    if (run.flutter) out << " flutter";
    if (run.flutter && run.flutter->speed_of_sound)
      out << "(+ matched point, a_inf = " << *run.flutter->speed_of_sound << ")";
    if (run.response) out << " response";
    if (run.sweep)
      out << " sweep(" << ToString(run.sweep->parameter) << ", " << run.sweep->values.size()
          << " values)";
    if (run.statistics)
      out << " statistics(" << run.statistics->samples << " samples x "
          << run.statistics->levels.size() << " levels; the others per sample)";
    out << "\n";
  }
  return kExitOk;
}

}  // namespace bladerow::cli
