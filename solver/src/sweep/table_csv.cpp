/// @file table_csv.cpp
/// The results table of a sweep as CSV: its columns, one line per case, the
/// durable write, and reading back with a torn last line dropped (sweep.hpp).

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/sweep.hpp"

namespace indentlab {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kResultColumns = {"contact_speed",
                                                 "contact_speed_reference",
                                                 "contact_speed_error",
                                                 "regime",
                                                 "load",
                                                 "dx",
                                                 "steps",
                                                 "wall_seconds",
                                                 "status",
                                                 "message"};

std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"')
      q += "\"\"";
    else if (c == '\n' || c == '\r')
      q += ' ';
    else
      q += c;
  }
  return q + "\"";
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string optional_number(const std::optional<double>& v) {
  return v ? number(*v) : std::string();
}

/// Split one CSV line (no newline) into fields; false if a quote is unbalanced.
bool split_csv(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  std::string cur;
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return !in_quotes;
}

std::optional<double> parse_optional(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') throw IoError("not a number: '" + s + "'");
  return v;
}

} // namespace

std::vector<std::string> sweep_columns(const SweepSpec& spec) {
  std::vector<std::string> c = {"case"};
  for (const auto& a : spec.axes)
    c.push_back(a.key);
  c.insert(c.end(), kResultColumns.begin(), kResultColumns.end());
  if (sweep_slides(spec)) c.insert(std::find(c.begin(), c.end(), "regime") + 1, "sliding_regime");
  return c;
}

bool sweep_slides(const SweepSpec& spec) {
  return spec.base.sliding() || std::any_of(spec.axes.begin(), spec.axes.end(),
                                            [](const SweepAxis& a) { return a.key == "motion.U"; });
}

std::string sweep_csv_line(const SweepRow& r) {
  std::string line = std::to_string(r.case_index);
  auto field = [&line](const std::string& v) {
    line.push_back(',');
    line.append(v);
  };
  for (const auto& v : r.values)
    field(quote(v));
  field(optional_number(r.contact_speed));
  field(optional_number(r.contact_speed_reference));
  field(optional_number(r.contact_speed_error));
  field(quote(r.regime));
  if (r.sliding_regime) field(quote(*r.sliding_regime));
  field(optional_number(r.load));
  field(optional_number(r.dx));
  field(r.steps ? std::to_string(*r.steps) : std::string());
  field(number(r.wall_seconds));
  field(quote(r.status));
  field(quote(r.message));
  line.push_back('\n');
  return line;
}

std::vector<SweepRow> read_sweep_csv(const std::string& path, const std::vector<std::string>& columns,
                                     bool* torn) {
  if (torn) *torn = false;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read '" + path + "': " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<SweepRow> rows;
  std::size_t pos = 0;
  long line_no = 0;
  std::vector<std::string> f;
  const bool sliding = std::find(columns.begin(), columns.end(), "sliding_regime") != columns.end();
  const std::size_t naxes = columns.size() - 1 - kResultColumns.size() - (sliding ? 1 : 0);
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) { // torn last line: written only in part
      if (torn) *torn = true;
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    const std::string where = path + " line " + std::to_string(line_no);
    if (!split_csv(line, f)) throw IoError(where + ": unbalanced quotes");
    if (line_no == 1) {
      if (f != columns) throw IoError(path + ": the header does not match this sweep's columns");
      continue;
    }
    if (f.size() != columns.size())
      throw IoError(where + ": " + std::to_string(f.size()) + " fields, expected " +
                    std::to_string(columns.size()));
    try {
      SweepRow r;
      std::size_t k = 0;
      r.case_index = std::stol(f[k++]);
      for (std::size_t a = 0; a < naxes; ++a)
        r.values.push_back(f[k++]);
      r.contact_speed = parse_optional(f[k++]);
      r.contact_speed_reference = parse_optional(f[k++]);
      r.contact_speed_error = parse_optional(f[k++]);
      r.regime = f[k++];
      if (sliding) r.sliding_regime = f[k++];
      r.load = parse_optional(f[k++]);
      r.dx = parse_optional(f[k++]);
      if (!f[k].empty()) r.steps = std::stol(f[k]);
      ++k;
      r.wall_seconds = parse_optional(f[k++]).value_or(0.0);
      r.status = f[k++];
      r.message = f[k++];
      rows.push_back(std::move(r));
    } catch (const std::exception& e) {
      throw IoError(where + ": malformed row (" + e.what() + ")");
    }
  }
  if (line_no == 0 && !(torn && *torn)) throw IoError(path + ": empty (no header)");
  return rows;
}

void write_sweep_csv(const std::string& path, const std::vector<std::string>& columns,
                     std::vector<SweepRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.case_index < b.case_index; });
  std::string text;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) text.push_back(',');
    text.append(quote(columns[i]));
  }
  text += "\n";
  for (const auto& r : rows)
    text += sweep_csv_line(r);
  write_file_atomically(path, text, PartialName::PerProcess);
}

} // namespace indentlab
