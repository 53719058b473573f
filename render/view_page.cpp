#include "render/view_page.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/error.h"
#include "engine/output_dir.h"
#include "render/view_assets.h"

namespace scout::render {

namespace {

const char* const kBodyColumns[] = {
    "t", "x", "y", "z", "forward_mps", "pitch_deg", "roll_deg", "yaw_deg", "body_contact"};
const char* const kLegColumns[] = {"hip_deg",   "leg_deg",    "len_m",     "phase",
                                   "cmd_nm",    "torque_nm",  "slip_clip", "motor_clip",
                                   "true_slip", "toe_contact"};
// What the page cannot do without: the pose.
const char* const kRequiredBody[] = {"t", "x", "z", "pitch_deg"};
const char* const kRequiredLeg[] = {"hip_deg", "len_m"};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool is_flag(const std::string& name) {
  return ends_with(name, "_clip") || ends_with(name, "_slip") || ends_with(name, "_contact");
}

// Decimals kept: 0.1 ms, 0.01 deg, 0.1 mm, 1 mm/s, 0.01 N m: finer than a page shows.
int decimals(const std::string& name) {
  if (is_flag(name) || ends_with(name, "phase")) return 0;
  if (ends_with(name, "_deg") || ends_with(name, "_nm")) return 2;
  if (ends_with(name, "_mps")) return 3;
  return 4;
}

void append_number(std::string& out, double v, int digits) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, digits);
  char* end = res.ptr;
  if (digits > 0) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  std::string text(buf, end);
  if (text == "-0") text = "0";
  out += text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": not found (or not readable)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// JSON text made safe inside a <script> element: "</" becomes "<\/" (the same string).
std::string script_safe(std::string json) {
  for (size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3))
    json.replace(at, 2, "<\\/");
  return json;
}

void require_columns(const LogTable& table, const std::vector<std::string>& legs,
                     const std::string& path) {
  std::vector<std::string> needed(std::begin(kRequiredBody), std::end(kRequiredBody));
  for (const std::string& leg : legs)
    for (const char* c : kRequiredLeg) needed.push_back(leg + "_" + c);
  for (const std::string& name : needed)
    if (table.column(name) < 0)
      throw Error(path + ": no column '" + name + "' (model.json's legs and the log differ)");
  if (table.rows() == 0) throw Error(path + ": no rows (the run stopped at its first tick)");
}

std::string replace_marker(std::string page, const std::string& marker, const std::string& with) {
  const size_t at = page.find(marker);
  if (at == std::string::npos) throw Error("the compiled-in view page lacks " + marker);
  return page.replace(at, marker.size(), with);
}

}  // namespace

std::vector<std::string> view_columns(const std::vector<std::string>& leg_names) {
  std::vector<std::string> cols(std::begin(kBodyColumns), std::end(kBodyColumns));
  for (const std::string& leg : leg_names)
    for (const char* c : kLegColumns) cols.push_back(leg + "_" + c);
  return cols;
}

LogTable decimate(const LogTable& table, size_t stride) {
  if (stride < 1) stride = 1;
  LogTable out;
  out.names = table.names;
  out.columns.resize(table.columns.size());
  for (size_t c = 0; c < table.columns.size(); ++c) {
    const std::vector<double>& in = table.columns[c];
    const bool flag = is_flag(table.names[c]);
    for (size_t r = 0; r < in.size(); r += stride) {
      double v = in[r];
      if (flag)
        for (size_t k = r + 1; k < r + stride && k < in.size(); ++k) v = std::max(v, in[k]);
      out.columns[c].push_back(v);
    }
  }
  return out;
}

size_t view_stride(const LogTable& table, const ViewOptions& options) {
  const int t = table.column("t");
  const size_t rows = table.rows();
  size_t stride = 1;
  if (t >= 0 && rows >= 2) {
    const double dt_s = table.columns[t][1] - table.columns[t][0];
    if (dt_s > 0) stride = std::max<size_t>(1, std::lround(options.sample_interval_s / dt_s));
  }
  const size_t max_rows = std::max<size_t>(options.max_rows, 2);
  while ((rows + stride - 1) / stride > max_rows) ++stride;
  return stride;
}

std::string view_data_json(const LogTable& table) {
  std::string out = "{\"rows\": " + std::to_string(table.rows()) + ", \"columns\": {";
  for (size_t c = 0; c < table.columns.size(); ++c) {
    out += (c ? ",\n\"" : "\n\"") + table.names[c] + "\": [";
    const int digits = decimals(table.names[c]);
    for (size_t r = 0; r < table.columns[c].size(); ++r) {
      if (r) out += ',';
      append_number(out, table.columns[c][r], digits);
    }
    out += ']';
  }
  return out + "}}";
}

std::vector<std::string> model_json_leg_names(const std::string& text, const std::string& path) {
  // The file is engine/model_json's: leg names are column names (no escapes).
  std::vector<std::string> names;
  const size_t legs = text.find("\"legs\"");
  const std::string key = "{\"name\": \"";
  for (size_t at = legs == std::string::npos ? legs : text.find(key, legs); at != std::string::npos;
       at = text.find(key, at + 1)) {
    const size_t begin = at + key.size(), end = text.find('"', begin);
    if (end == std::string::npos) break;
    names.push_back(text.substr(begin, end - begin));
  }
  if (names.empty()) throw Error(path + ": no legs (not a model.json written by scoutsim run)");
  return names;
}

std::string view_page(const std::string& dir, const ViewOptions& options) {
  if (!std::filesystem::is_directory(dir)) throw Error(dir + ": no such folder");
  const std::string model_path = dir + "/model.json", log_path = dir + "/log.csv";
  if (!std::filesystem::exists(log_path))
    throw Error(log_path + ": not found (is " + dir + " a run's output folder?)");
  if (!std::filesystem::exists(model_path))
    throw Error(model_path +
                ": not found (runs write it since scoutsim view exists; run the scenario again)");
  const std::string model = read_text(model_path);
  const std::vector<std::string> legs = model_json_leg_names(model, model_path);
  const LogTable table = read_log_table(log_path, view_columns(legs));
  require_columns(table, legs, log_path);
  const LogTable rows = decimate(table, view_stride(table, options));
  const std::string summary_path = dir + "/summary.json";
  const std::string summary =
      std::filesystem::exists(summary_path) ? read_text(summary_path) : std::string("null");
  const std::string data =
      "<script type=\"application/json\" id=\"model-json\">" + script_safe(model) + "</script>\n" +
      "<script type=\"application/json\" id=\"summary-json\">" + script_safe(summary) +
      "</script>\n" + "<script type=\"application/json\" id=\"run-json\">" +
      script_safe(view_data_json(rows)) + "</script>";
  std::string page = replace_marker(kViewHtml, "<!--SCOUTSIM_DATA-->", data);
  return replace_marker(page, "<!--SCOUTSIM_SCRIPT-->",
                        std::string("<script>\n") + kViewJs + "</script>");
}

std::string write_view(const std::string& dir, const ViewOptions& options) {
  if (!std::filesystem::is_directory(dir)) throw Error(dir + ": no such folder");
  OutputDir out(dir);  // first, so that the page is read from files no run is replacing
  const std::string page = view_page(dir, options);
  write_text_file(out.partial("view.html"), page);
  out.commit();
  return dir + "/view.html";
}

}  // namespace scout::render
