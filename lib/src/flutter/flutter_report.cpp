// FlutterSummary::BriefReport / FullReport (flutter_search.hpp).
#include <iomanip>
#include <sstream>

#include "bladerow/flutter/flutter_search.hpp"

namespace bladerow {

namespace {

std::string describe(const FlutterCrossing& c) {
  std::ostringstream os;
  os << std::setprecision(8) << "k_F = " << c.k << ", V_F/(b omega0) = " << c.speed
     << ", omega_F/omega0 = " << c.nu_bar << std::setprecision(4) << " (branch " << c.branch;
  if (!c.dominant_phases.empty()) {
    const PhaseContent& p = c.dominant_phases.front();
    os << ", dominant r = " << p.r << ", beta = " << p.beta_deg << " deg";
  }
  os << ")";
  return os.str();
}

std::string range(const FlutterSummary& s) {
  std::ostringstream os;
  os << "k in [" << s.k_min << ", " << s.k_max << "]";
  return os.str();
}

std::string cost(const FlutterSummary& s) {
  std::ostringstream os;
  os << std::setprecision(3) << s.branches << " branches, " << s.locus_points << " k-points, "
     << s.eigen_solves << " eigen-solves, " << s.total_seconds << " s";
  if (s.search == "critical") {
    os << "; critical search: " << s.value_solves
       << " eigenvalue-only solves, scan stopped at k = " << s.scan_stop_k
       << (s.tail_certificate                           ? " by the tail certificate"
           : s.scan_stop_k > s.k_min && !s.all_branches ? " by the frequency floor"
                                                        : " (end of grid)");
    if (s.side_probes > 0) {
      os << "; cusp sides (docs/compressible.md §9): " << s.side_probes << " probe tables, "
         << s.flagged_sides << " flagged, " << s.side_points << " extra points";
    }
  }
  return os.str();
}

}  // namespace

std::string FlutterSummary::BriefReport() const {
  std::ostringstream os;
  const FlutterCrossing* c = critical();
  switch (status) {
    case FlutterStatus::Flutter:
      os << "Flutter: " << describe(*c) << "; " << crossings.size()
         << (search == "critical" ? " refined onset crossing(s) over " : " crossing(s) over ")
         << range(*this);
      break;
    case FlutterStatus::NotConverged:
      os << "Not converged: the critical crossing reached |mu_bar| = " << std::abs(c->mu_bar)
         << " after " << c->iterations << " iterations; " << describe(*c);
      break;
    case FlutterStatus::StableOverRange:
      os << "Stable over " << range(*this) << ": no branch crosses mu_bar = 0";
      break;
    case FlutterStatus::UnstableOverRange:
      os << "Unstable over " << range(*this) << ": " << unstable_at_k_max.size()
         << " branch(es) have mu_bar > 0 at every k, no crossing";
      break;
    case FlutterStatus::UnstableAtKMax:
      os << "Unstable at k_max = " << k_max
         << " (the lowest speed of the range): " << unstable_at_k_max.size()
         << " branch(es) have mu_bar > 0 there";
      if (c) os << "; lowest onset crossing inside: " << describe(*c);
      break;
  }
  if (!all_branches) {
    os << (certified ? " (tracked subset " + path + ", certified at every k)"
                     : " (UNCERTIFIED: tracked subset " + path + ", " +
                           std::to_string(uncertified_solves) +
                           " k value(s) where an unstable branch outside it cannot be excluded" +
                           (continued_solves > 0 ? ", " + std::to_string(continued_solves) +
                                                       " of them continued from the previous k"
                                                 : std::string()) +
                           ")");
  }
  os << " [" << cost(*this) << "]";
  return os.str();
}

std::string FlutterSummary::FullReport() const {
  std::ostringstream os;
  os << BriefReport() << "\n";
  os << "Eigen-solver: " << eigen_solver << " (path " << path << ", " << groups
     << (groups == 1 ? " block" : " blocks") << "), N = " << blades << ", " << range(*this) << "\n";
  os << "Crossings (" << crossings.size() << ", by speed):\n";
  os << "  branch  direction        k_F            nu_F         V_F/(b omega0)   |mu_bar|  "
        "    dk_F  iter  converged  dominant r (beta deg, |Y_r|)\n";
  for (const FlutterCrossing& c : crossings) {
    os << "  " << std::setw(6) << c.branch << "  " << std::setw(9) << ToString(c.direction) << "  "
       << std::setprecision(10) << std::setw(14) << c.k << "  " << std::setw(14) << c.nu_bar << "  "
       << std::setw(14) << c.speed << "  " << std::setprecision(2) << std::setw(8)
       << std::abs(c.mu_bar) << "  " << std::setw(8) << c.k_uncertainty << "  " << std::setw(4)
       << c.iterations << "  " << std::setw(9) << (c.converged ? "yes" : "no") << " ";
    for (const PhaseContent& p : c.dominant_phases) {
      os << " " << p.r << " (" << std::setprecision(4) << p.beta_deg << ", " << std::setprecision(3)
         << p.content << ")";
    }
    os << "\n";
  }
  os << std::setprecision(4) << "Cost: " << locus_points << " locus points, " << eigen_solves
     << " eigen-solves (" << eigen_seconds << " s), " << aero_evaluations << " aerodynamic tables ("
     << aero_seconds << " s), " << ambiguous_steps << " ambiguous steps, total " << total_seconds
     << " s\n";
  return os.str();
}

}  // namespace bladerow
