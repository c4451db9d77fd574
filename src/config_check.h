#pragma once
/// @file config_check.h
/// The range checks every config struct's Validate() uses (internal to the library): one message
/// format for all, "FIELD = VALUE is out of range; accepted: RANGE".

#include <string>

namespace naokick::detail {

/// Throws std::invalid_argument("FIELD = VALUE is out of range; accepted: RANGE") unless `ok`.
void Require(bool ok, const std::string& field, double value, const char* range);

/// v is finite and within [lo, hi].
bool In(double v, double lo, double hi) noexcept;

}  // namespace naokick::detail
