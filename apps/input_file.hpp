#pragma once
// What the tool reads as input (the case file, a blade CSV table) must be a regular file of a
// bounded size: a directory, a device (/dev/zero: endless), a FIFO (blocks until someone writes)
// or a huge file is refused up front, naming the path.
#include <cstdint>
#include <string>

namespace bladerow::cli {

/// The largest files read: a case file 64 MiB (2^20 inline values are ~20 MiB), a CSV table
/// 256 MiB (2^20 blades with every property, ~100 bytes a row).
inline constexpr std::uintmax_t kMaxCaseFileBytes = std::uintmax_t{64} << 20;
inline constexpr std::uintmax_t kMaxTableFileBytes = std::uintmax_t{256} << 20;

/// "" if `path` is a readable regular file of at most `max_bytes`; else what is wrong, e.g.
/// "is a directory, not a case file", "is not a regular file (a device or a FIFO)",
/// "cannot be read", "is 300 MiB, more than the 64 MiB a case file may have". `what` names
/// the kind of file ("a case file", "a CSV file").
/// `streams`: a FIFO or a character device is acceptable (the caller reads at most max_bytes
/// + 1 bytes of it and refuses more).
std::string input_file_problem(const std::string& path, const std::string& what,
                               std::uintmax_t max_bytes, bool streams = false);

}  // namespace bladerow::cli
