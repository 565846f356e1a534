#pragma once
// Running a validated case: every analysis of every run, tables written into a directory.
// The result tables and their columns are stable names (docs/app.md, issue 6):
//   blades.csv        blade,mu,r_alpha,x_alpha,a,omega_h,omega_alpha,zeta_h,zeta_alpha
//   eigenvalues.csv   k,mode,gamma_re,gamma_im,mu_bar,nu_bar,dominant_r
//   mode_shapes.csv   k,mode,blade,h_re,h_im,alpha_re,alpha_im
//   mode_ibpa.csv     k,mode,r,magnitude
//   flutter.csv       parameter,value,k_F,nu_F,V_F,omega_F,dominant_r,status
//   flutter_crossings.csv  parameter,value,branch,direction,k,nu_bar,V,mu_bar,dominant_r,converged
//   flutter_modes.csv parameter,value,blade,h_re,h_im,alpha_re,alpha_im
//   response.csv, response_tuned.csv  R,k,omega_ratio,blade,h_re,h_im,alpha_re,alpha_im
//   response_peaks.csv  R,row,dof,omega_ratio,blade,amplitude
#include <string>

#include "analysis.hpp"
#include "case.hpp"
#include "json_writer.hpp"
#include "progress.hpp"

namespace bladerow::cli {

/// Work units of the whole case, for the progress bar (an estimate).
double estimate_units(const Case& c);

/// Runs `run` writing its tables into `dir` (which exists) and its summary into `json` (an
/// object is opened and closed). Throws what the library throws, or Interrupted.
void run_one(const Case& c, const RunSpec& run, const std::string& dir, Progress& progress,
             JsonWriter& json, const RunOptions& options = {});

/// Whether `a` runs in `run`: present, and not a quantity of the run's [statistics] study
/// (then only the study runs).
bool runs_in(const Analysis& a, const RunSpec& run);

/// The "tables" object of results.json: for each table, its columns with their meaning/unit.
void describe_tables(JsonWriter& json);
/// The "conventions" object of results.json.
void describe_conventions(JsonWriter& json);

}  // namespace bladerow::cli
