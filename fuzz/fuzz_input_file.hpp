#pragma once
// The fuzz input as a file: the readers under test (read_case, read_blade_csv) take paths, so
// each input is written to a private scratch folder first (created once per process under
// $TMPDIR, else /dev/shm (memory: ~25 times more executions per second than a disk), else
// /tmp; removed at exit). The folder also holds a small valid blade table, `blades.csv`
// (4 blades), so that case files naming it reach the explicit-mistuning path.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace bladerow::fuzz {

class ScratchDir {
 public:
  ScratchDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::error_code ec;
    const std::string base = tmp != nullptr                                  ? tmp
                             : std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm"
                                                                             : "/tmp";
    std::string templ = base + "/bladerow-fuzz-XXXXXX";
    if (mkdtemp(templ.data()) == nullptr) std::abort();
    dir_ = templ;
    std::ofstream(dir_ + "/blades.csv") << "blade,omega_alpha,zeta_alpha\n"
                                           "0,1.01,0.001\n1,0.99,0.002\n2,1.0,0\n3,1.02,0\n";
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  /// Writes `data` to DIR/name and returns the path.
  std::string write(const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const std::string path = dir_ + "/" + name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
  }

 private:
  std::string dir_;
};

/// One scratch folder per process.
inline const ScratchDir& scratch() {
  static const ScratchDir dir;
  return dir;
}

}  // namespace bladerow::fuzz
