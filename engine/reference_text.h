// Small text helpers shared by the generated file references (model_fields.cpp,
// scenario_fields.cpp).
#pragma once

#include <string>

namespace scout {

// A number as a reference shows it: up to 6 significant digits, "1e6" not "1e+06",
// "0" not "-0".
std::string reference_number(double v);

// Text made safe for a Markdown table cell (a '|' would end the cell).
std::string table_cell(const std::string& text);

}  // namespace scout
