#include "config_check.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace naokick::detail {

void Require(bool ok, const std::string& field, double value, const char* range) {
  if (ok) return;
  std::ostringstream msg;
  msg << field << " = " << value << " is out of range; accepted: " << range;
  throw std::invalid_argument(msg.str());
}

bool In(double v, double lo, double hi) noexcept { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace naokick::detail
