#pragma once
// bladerow: flutter and forced response of mistuned blade rows (Kaza & Kielb 1981).
// The one include for library users: the model types and the façade.
//
//   Problem p{row, AeroSource::whitehead(geometry)};    // problem.hpp, aero_source.hpp
//   AnalysisOptions o;                                  // analysis_options.hpp, method.hpp
//   FlutterResult f = solve_flutter(p, o);              // analysis.hpp
//   if (!f.IsSolutionUsable()) ... f.message ...        // summary.hpp
//
// Rows are built with structure/blade_row.hpp (make_tuned_row) and mistuned with
// structure/mistuning.hpp (alternating / random / rogue deviations); conventions are stated in
// those headers and in analysis.hpp.
#include "bladerow/aero/cascade_geometry.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/aero_source.hpp"
#include "bladerow/analysis.hpp"
#include "bladerow/analysis_options.hpp"
#include "bladerow/method.hpp"
#include "bladerow/problem.hpp"
#include "bladerow/structure/blade_properties.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "bladerow/summary.hpp"
#include "bladerow/version.hpp"
