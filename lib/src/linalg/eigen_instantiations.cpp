// The one copy of the Eigen decompositions declared in eigen_instantiations.hpp (build time).
#include "linalg/eigen_instantiations.hpp"

template class Eigen::ComplexEigenSolver<Eigen::MatrixXcd>;
template class Eigen::ComplexSchur<Eigen::MatrixXcd>;
template class Eigen::HessenbergDecomposition<Eigen::MatrixXcd>;
template class Eigen::PartialPivLU<Eigen::MatrixXcd>;
template class Eigen::PartialPivLU<Eigen::MatrixXd>;
template class Eigen::FullPivLU<Eigen::MatrixXcd>;
template class Eigen::JacobiSVD<Eigen::MatrixXcd>;
