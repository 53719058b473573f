// Names that become log.csv columns (legs, pairs, controller channels) must make good
// CSV and pandas column names.
#pragma once

#include <string>

namespace scout {

// Letters, digits and '_', not starting with a digit, 1 to 64 characters.
inline bool is_column_name(const std::string& s) {
  if (s.empty() || s.size() > 64 || (s[0] >= '0' && s[0] <= '9')) return false;
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
      return false;
  return true;
}

constexpr const char* kColumnNameRule = "letters, digits and '_' only, not starting with a digit";

}  // namespace scout
