// The small pieces of JSON that summary.json is written with.
#pragma once

#include <string>

namespace scout {

// A number as summary.json writes it (6 significant digits), null when not finite.
std::string json_number(double v);

// A string, quoted and escaped.
std::string json_string(const std::string& s);

}  // namespace scout
