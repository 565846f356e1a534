#include "bladerow/solvers/eigenmode.hpp"

#include <stdexcept>

namespace bladerow {

double inverse_participation_ratio(const Eigen::MatrixXcd& blades) {
  if (blades.rows() == 0) throw std::invalid_argument("inverse_participation_ratio: no blades");
  const Eigen::VectorXd a2 = blades.rowwise().squaredNorm();
  const double sum2 = a2.sum();
  if (!(sum2 > 0.0)) throw std::invalid_argument("inverse_participation_ratio: zero mode shape");
  return a2.squaredNorm() / (sum2 * sum2);
}

}  // namespace bladerow
