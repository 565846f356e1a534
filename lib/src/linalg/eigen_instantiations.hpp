#pragma once
// Build time only: explicit instantiation declarations of the Eigen decompositions that many
// translation units use on the library's matrix types. With them, a TU that calls e.g.
// ComplexEigenSolver<MatrixXcd>::compute() does not instantiate and optimise its own copy
// (~5-15 s of GCC -O3 CPU per TU and decomposition); the one copy is compiled in
// eigen_instantiations.cpp (compiled into the library, so every target that links it
// resolves these symbols). Same source, same flags: the same machine code as the copies
// it replaces.
//
// This header reaches the library, the tool, the tests and the benchmarks through their
// precompiled headers only (cmake/bladerowPrecompiledHeaders.cmake); no source includes it,
// and without it (-DBLADEROW_PCH=OFF) every TU instantiates its own copy as before. A type added
// here must be added to the .cpp too (a missing one is an undefined symbol at link time).
#include <Eigen/Dense>

extern template class Eigen::ComplexEigenSolver<Eigen::MatrixXcd>;
extern template class Eigen::ComplexSchur<Eigen::MatrixXcd>;
extern template class Eigen::HessenbergDecomposition<Eigen::MatrixXcd>;
extern template class Eigen::PartialPivLU<Eigen::MatrixXcd>;
extern template class Eigen::PartialPivLU<Eigen::MatrixXd>;
extern template class Eigen::FullPivLU<Eigen::MatrixXcd>;
extern template class Eigen::JacobiSVD<Eigen::MatrixXcd>;
