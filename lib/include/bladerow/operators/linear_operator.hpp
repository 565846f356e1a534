#pragma once
// The one operator concept every blade-row solver is written against (after Spectra's
// "anything with rows(), cols() and perform_op()"), so the dense E-matrix system, the dense
// physical system and the structured operators (block-circulant by FFT, low-rank corrected)
// plug into the same eigen / response code and the same cross-check tests.
//
// A type Op models LinearOperator when, for complex vectors of length n = rows() = cols():
//
//   Eigen::Index rows() const;
//   Eigen::Index cols() const;
//   void perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
//                   Eigen::Ref<Eigen::VectorXcd> y) const;            // y = Op x
//   ShiftSolver shift_solver(std::complex<double> sigma) const;       // factorise Op - sigma I
//
// and ShiftSolver (the factorisation, done once per shift and reused for any number of
// right-hand sides, "analyse once, factorise many") offers
//
//   Eigen::MatrixXcd solve(const Eigen::Ref<const Eigen::MatrixXcd>& b) const;  // (Op - sigma
//   I)^{-1} b
//
// shift_solver throws SingularSystemError (singular_system_error.hpp) when Op - sigma I is
// singular to working precision; it never returns a factorisation that produces Inf/NaN.
#include <Eigen/Core>
#include <complex>
#include <type_traits>
#include <utility>

namespace bladerow {

namespace detail {
template <class Op, class = void>
struct is_linear_operator_impl : std::false_type {};

template <class Op>
struct is_linear_operator_impl<
    Op,
    std::void_t<
        decltype(std::declval<const Op&>().rows()), decltype(std::declval<const Op&>().cols()),
        decltype(std::declval<const Op&>().perform_op(
            std::declval<const Eigen::VectorXcd&>(), std::declval<Eigen::Ref<Eigen::VectorXcd>>())),
        decltype(std::declval<const Op&>()
                     .shift_solver(std::complex<double>())
                     .solve(std::declval<const Eigen::MatrixXcd&>()))>> : std::true_type {};
}  // namespace detail

/// True when Op models the LinearOperator concept above (use in static_assert).
template <class Op>
inline constexpr bool is_linear_operator_v = detail::is_linear_operator_impl<Op>::value;

}  // namespace bladerow
