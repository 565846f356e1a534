#pragma once
// Internal: the façade's input checks (messages name the façade's fields) and the wrapper
// that turns the layers' exceptions into a Summary's status (summary.hpp's table).
#include <chrono>
#include <new>
#include <stdexcept>
#include <string>

#include "bladerow/operators/singular_system_error.hpp"
#include "bladerow/problem.hpp"
#include "bladerow/summary.hpp"

namespace bladerow::detail {

std::string number(double v);  ///< %.17g
/// Empty when admissible, else the message.
std::string band_error(const FrequencyBand& band);
std::string row_and_source_error(const Problem& problem);
std::string k_range_error(const FlutterRange& range);

/// Throws std::invalid_argument(message) unless it is empty.
inline void require(const std::string& message) {
  if (!message.empty()) throw std::invalid_argument(message);
}
/// k > 0 and finite ("k must be ...").
void require_k(double k);
/// options.method serves `analysis` (method.hpp's table).
void require_serves(Method method, AnalysisKind analysis);

/// Runs body() and records its wall time in out.seconds; an exception becomes out.status and
/// out.message (summary.hpp). body sets the status on success.
template <class Body>
void guarded(Summary& out, Body&& body) {
  const auto start = std::chrono::steady_clock::now();
  try {
    body();
  } catch (const SingularSystemError& e) {
    out.status = Status::Singular;
    out.message = e.what();
  } catch (const std::invalid_argument& e) {
    out.status = Status::InvalidInput;
    out.message = e.what();
  } catch (const std::out_of_range& e) {
    out.status = Status::InvalidInput;
    out.message = e.what();
  } catch (const std::domain_error& e) {
    out.status = Status::InvalidInput;
    out.message = e.what();
  } catch (const std::bad_alloc&) {
    out.status = Status::OutOfMemory;
    out.message = "out of memory (std::bad_alloc)";
  } catch (const std::length_error& e) {
    out.status = Status::OutOfMemory;
    out.message = e.what();
  } catch (const std::exception& e) {
    out.status = Status::Failed;
    out.message = e.what();
  } catch (...) {
    out.status = Status::Failed;
    out.message = "unknown exception";
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace bladerow::detail
