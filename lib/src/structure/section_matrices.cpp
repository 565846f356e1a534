#include "bladerow/structure/section_matrices.hpp"

#include <complex>

#include "structure/validation.hpp"

namespace bladerow {

SectionMatrices section_matrices(const BladeProperties& blade, double omega0, DofModel dof) {
  blade.validate();
  detail::require_positive("section_matrices: ", "omega0", omega0);
  using cd = std::complex<double>;
  const double gamma_h = blade.omega_h / omega0;          // eq. (11)
  const double gamma_alpha = blade.omega_alpha / omega0;  // eq. (11)
  const double r2 = blade.r_alpha * blade.r_alpha;
  const cd g_kh = blade.mu * gamma_h * gamma_h * cd(1.0, 2.0 * blade.zeta_h);
  const cd g_ka = blade.mu * r2 * gamma_alpha * gamma_alpha * cd(1.0, 2.0 * blade.zeta_alpha);

  SectionMatrices m;
  switch (dof) {
    case DofModel::Coupled:
      m.G = Eigen::MatrixXcd::Zero(2, 2);
      m.G(0, 0) = 1.0 / g_kh;
      m.G(1, 1) = 1.0 / g_ka;
      m.D.resize(2, 2);  // mu [[1/G_Kh, x/G_Kh], [x/G_Ka, r^2/G_Ka]]
      m.D(0, 0) = blade.mu / g_kh;
      m.D(0, 1) = blade.mu * blade.x_alpha / g_kh;
      m.D(1, 0) = blade.mu * blade.x_alpha / g_ka;
      m.D(1, 1) = blade.mu * r2 / g_ka;
      break;
    case DofModel::TorsionOnly:
      m.G = Eigen::MatrixXcd::Constant(1, 1, 1.0 / g_ka);
      m.D = Eigen::MatrixXcd::Constant(1, 1, blade.mu * r2 / g_ka);
      break;
    case DofModel::BendingOnly:
      m.G = Eigen::MatrixXcd::Constant(1, 1, 1.0 / g_kh);
      m.D = Eigen::MatrixXcd::Constant(1, 1, blade.mu / g_kh);
      break;
  }
  return m;
}

}  // namespace bladerow
