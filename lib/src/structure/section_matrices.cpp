#include "bladerow/structure/section_matrices.hpp"

#include <complex>

#include "structure/section_stiffness.hpp"

namespace bladerow {

SectionMatrices section_matrices(const BladeProperties& blade, double omega0, DofModel dof) {
  const auto [r2, g_kh, g_ka] = detail::section_stiffness(blade, omega0, "section_matrices: ");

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
