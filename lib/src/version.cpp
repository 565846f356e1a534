#include "bladerow/version.hpp"

namespace bladerow {

std::string version() {
  return "0.1.0";
}

}  // namespace bladerow
