// Input files (input_file.hpp).
#include "input_file.hpp"

#include <filesystem>
#include <fstream>

namespace bladerow::cli {

std::string input_file_problem(const std::string& path, const std::string& what,
                               std::uintmax_t max_bytes, bool streams) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return "cannot be read (no such file)";
  if (fs::is_directory(status)) return "is a directory, not " + what;
  if (!fs::is_regular_file(status)) {
    if (streams && (fs::is_fifo(status) || fs::is_character_file(status))) return "";
    return "is not a regular file (a device, a FIFO or a socket), not " + what;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return "cannot be read";
  if (size > max_bytes)
    return "is " + std::to_string(size >> 20) + " MiB, more than the " +
           std::to_string(max_bytes >> 20) + " MiB " + what + " may have";
  if (!std::ifstream(path)) return "cannot be read";
  return "";
}

}  // namespace bladerow::cli
