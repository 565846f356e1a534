// bladerow aero: Whitehead's cascade coefficients (lib/include/bladerow/aero/whitehead.hpp) as
// CSV, one row per interblade phase angle beta_r = 2 pi r / N, r = 0 .. N-1 (--blades N), or
// one row, r = 0, for a given angle (--beta DEG). Numbers use %.17g, so they read back to the
// exact doubles the library returned.
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "args.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "command.hpp"

namespace bladerow::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
constexpr long kMaxBlades = 100000;

constexpr const char* kHeader =
    "r,beta_deg,l_hh_re,l_hh_im,l_ha_re,l_ha_im,l_ah_re,l_ah_im,l_aa_re,l_aa_im,"
    "l_wh_re,l_wh_im,l_wa_re,l_wa_im";

void append(std::string& line, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  line += buf;
}

std::string csv_row(long r, double beta_deg, const AeroCoefficients& c) {
  std::string line = std::to_string(r);
  append(line, beta_deg);
  for (const std::complex<double> z :
       {c.l_hh(), c.l_ha(), c.l_ah(), c.l_aa(), c.l_wh(), c.l_wa()}) {
    append(line, z.real());
    append(line, z.imag());
  }
  return line + "\n";
}

ArgParser make_parser() {
  ArgParser p("bladerow aero",
              "Unsteady aerodynamic coefficients of an infinite flat-plate cascade in\n"
              "incompressible flow (Whitehead 1960), as in Kaza & Kielb eq. (8)-(9).\n"
              "Give exactly one of --blades and --beta. Conventions: see\n"
              "lib/include/bladerow/aero/{cascade_geometry,coefficients}.hpp.\n"
              "Prints CSV: " +
                  std::string(kHeader));
  p.option("--gap-chord", "S", "gap over chord s/c, > 0")
      .option("--stagger", "DEG", "stagger angle [deg] from the axial direction, |DEG| < 90")
      .option("--k", "K", "reduced frequency omega b / V (b = semichord), > 0")
      .option("--blades", "N", "N rows, beta_r = 360 r / N deg for r = 0 .. N-1", false)
      .option("--beta", "DEG", "a single interblade phase angle [deg] (printed as r = 0)", false)
      .option("--axis", "A", "elastic axis a, semichords aft of mid-chord")
      .option("--terms", "M", "pressure modes per blade; 0 = default resolution", false);
  return p;
}

}  // namespace

int run_aero(const std::vector<std::string>& args, std::ostream& out) {
  ArgParser p = make_parser();
  p.parse(args);
  if (p.help_requested()) {
    p.print_help(out);
    return kExitOk;
  }

  CascadeGeometry geometry;
  geometry.gap_chord = p.real("--gap-chord");
  p.require(geometry.gap_chord > 0.0, "--gap-chord", "must be > 0");
  const double stagger_deg = p.real("--stagger");
  p.require(std::abs(stagger_deg) < 90.0, "--stagger", "must satisfy |stagger| < 90 deg");
  geometry.stagger = stagger_deg * kDegree;
  const double k = p.real("--k");
  p.require(k > 0.0, "--k", "must be > 0");
  const double axis = p.real("--axis");
  AeroOptions options;
  if (p.has("--terms")) options.terms = static_cast<int>(p.integer("--terms", 0, 1 << 20));

  if (p.has("--blades") == p.has("--beta"))
    throw UsageError(
        "bladerow aero: give exactly one of --blades N and --beta DEG "
        "(see 'bladerow aero --help')");

  std::ostringstream csv;  // written out only once every row is computed
  csv << kHeader << "\n";
  if (p.has("--beta")) {
    const double beta_deg = p.real("--beta");
    csv << csv_row(0, beta_deg,
                   cascade_coefficients(geometry, k, beta_deg * kDegree, axis, options));
  } else {
    const long blades = p.integer("--blades", 1, kMaxBlades);
    const std::vector<AeroCoefficients> all =
        cascade_coefficients_all(geometry, k, static_cast<int>(blades), axis, options);
    for (long r = 0; r < blades; ++r)
      csv << csv_row(r, 360.0 * static_cast<double>(r) / static_cast<double>(blades),
                     all[static_cast<std::size_t>(r)]);
  }
  out << csv.str();
  return kExitOk;
}

}  // namespace bladerow::cli
