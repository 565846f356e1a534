#include "linalg/lapack.hpp"

namespace bladerow::detail {

namespace {
std::mutex& lapack_mutex() {
  static std::mutex m;
  return m;
}

std::string lapack_message(const std::string& caller, const std::string& routine, int info,
                           const std::string& meaning) {
  std::string s = caller + ": LAPACK " + routine + " failed with info = " + std::to_string(info);
  if (info < 0) {
    s += " (argument " + std::to_string(-info) + " illegal: an internal error of bladerow)";
  } else if (!meaning.empty()) {
    s += " (" + meaning + ")";
  }
  return s;
}
}  // namespace

std::unique_lock<std::mutex> lapack_lock() {
  return std::unique_lock<std::mutex>(lapack_mutex());
}

LapackError::LapackError(const std::string& caller, const std::string& routine, int info,
                         const std::string& meaning)
    : std::runtime_error(lapack_message(caller, routine, info, meaning)),
      routine_(routine),
      info_(info) {}

void check_lapack_info(const std::string& caller, const std::string& routine, int info,
                       const std::string& meaning) {
  if (info != 0) throw LapackError(caller, routine, info, meaning);
}

int lapack_dimension(const std::string& caller, long long n) {
  if (n < 0 || n > 46340) {
    throw std::invalid_argument(caller + ": matrix dimension " + std::to_string(n) +
                                " outside [0, 46340] (LAPACK's int workspace sizes)");
  }
  return static_cast<int>(n);
}

}  // namespace bladerow::detail
