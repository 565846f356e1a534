#pragma once
// A rank's share of a study as bytes (study_mpi.cpp sends it to rank 0): its status, message
// and item outputs (study_runner.hpp), every double by its 8 bytes (so the gathered records
// are the same bits), integers fixed-width, strings length-prefixed. Host byte order: the
// ranks of one study run the same binary on one architecture.
#include <string>
#include <vector>

#include "bladerow/summary.hpp"
#include "statistics/study_runner.hpp"

namespace bladerow::detail {

struct RankPayload {
  Status status = Status::Converged;  ///< Failed when a sample threw on that rank
  std::string message;                ///< the exception's message then
  std::vector<ItemOutput> outputs;    ///< the rank's items, in its item order
};

std::vector<char> pack_payload(const RankPayload& payload);
/// The inverse of pack_payload; std::runtime_error for bytes that do not parse exactly.
RankPayload unpack_payload(const std::vector<char>& bytes);

}  // namespace bladerow::detail
