#include "psd/io/csv.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "psd/core/file.hpp"
#include "psd/core/error.hpp"

namespace psd::io {

namespace {

struct Field {
  std::string text;
  long column;  // 1-based character column where the field starts
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Splits one CSV line; quoted fields may contain commas and "" escapes.
// Spaces and tabs around a field are dropped, on both sides alike.
std::vector<Field> split_line(const std::string& line, const std::string& path, long line_no) {
  std::vector<Field> fields;
  std::size_t pos = 0;
  while (true) {
    Field f{"", static_cast<long>(pos) + 1};
    while (pos < line.size() && is_blank(line[pos])) ++pos;
    if (pos < line.size() && line[pos] == '"') {
      ++pos;
      bool closed = false;
      while (pos < line.size()) {
        if (line[pos] == '"') {
          if (pos + 1 < line.size() && line[pos + 1] == '"') {
            f.text += '"';
            pos += 2;
            continue;
          }
          closed = true;
          ++pos;
          break;
        }
        f.text += line[pos++];
      }
      if (!closed) throw InputError(path, line_no, f.column, "unterminated quoted field");
      while (pos < line.size() && is_blank(line[pos])) ++pos;
      if (pos < line.size() && line[pos] != ',')
        throw InputError(path, line_no, static_cast<long>(pos) + 1, "unexpected text after a quoted field");
    } else {
      const std::size_t end = line.find(',', pos);
      f.text = line.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      while (!f.text.empty() && is_blank(f.text.back())) f.text.pop_back();
      pos = end == std::string::npos ? line.size() : end;
    }
    fields.push_back(std::move(f));
    if (pos >= line.size()) break;
    ++pos;  // the comma
    if (pos == line.size()) {
      fields.push_back({"", static_cast<long>(pos) + 1});
      break;
    }
  }
  return fields;
}

struct Table {
  std::vector<Field> header;
  std::vector<std::vector<Field>> rows;
  std::vector<long> line_numbers;  // file line of each row
};

std::string read_content(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot open file");
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, 0, 0, "read error");
  return content;
}

// Lines end with \n, \r\n or a lone \r; a UTF-8 byte order mark before the
// header is dropped. `path` names the text in error messages.
Table parse_table(const std::string& content, const std::string& path) {
  std::size_t pos = content.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  Table t;
  std::string line;
  long line_no = 0;
  bool have_header = false;
  while (pos < content.size()) {
    const std::size_t end = content.find_first_of("\r\n", pos);
    line.assign(content, pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? content.size() : end + (content.compare(end, 2, "\r\n") == 0 ? 2 : 1);
    ++line_no;
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank line
    auto fields = split_line(line, path, line_no);
    if (!have_header) {
      t.header = std::move(fields);
      have_header = true;
      continue;
    }
    t.rows.push_back(std::move(fields));
    t.line_numbers.push_back(line_no);
  }
  if (!have_header) throw InputError(path, 0, 0, "file is empty (expected a header row)");
  if (t.rows.empty()) throw InputError(path, 1, 0, "header only: no data rows");
  return t;
}

double parse_number(const Field& f, const std::string& path, long line_no, const std::string& column_name) {
  double value = 0;
  const char* begin = f.text.data();
  const char* end = begin + f.text.size();
  if (!f.text.empty() && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (f.text.empty() || ec != std::errc() || ptr != end)
    throw InputError(path, line_no, f.column, "column '" + column_name + "': '" + f.text + "' is not a number");
  if (!std::isfinite(value))
    throw InputError(path, line_no, f.column, "column '" + column_name + "': '" + f.text + "' is not finite");
  return value;
}

}  // namespace

SampleSet read_sample_set_csv(const std::string& path) { return parse_sample_set_csv(read_content(path), path); }

SampleSet parse_sample_set_csv(const std::string& content, const std::string& path) {
  const Table t = parse_table(content, path);
  int weight_col = -1, id_col = -1, label_col = -1;
  std::vector<int> feature_cols;
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const auto& h = t.header[c];
    if (h.text.empty()) throw InputError(path, 1, h.column, "empty column name in the header");
    if (!seen.emplace(h.text, static_cast<int>(c)).second)
      throw InputError(path, 1, h.column, "duplicate column name '" + h.text + "'");
    if (h.text == "weight") weight_col = static_cast<int>(c);
    else if (h.text == "id") id_col = static_cast<int>(c);
    else if (h.text == "label") label_col = static_cast<int>(c);
    else {
      feature_cols.push_back(static_cast<int>(c));
      names.push_back(h.text);
    }
  }
  if (feature_cols.empty()) throw InputError(path, 1, 1, "no feature columns (K = 0): every column is weight, id or label");

  const auto n = static_cast<Eigen::Index>(t.rows.size());
  Matrix features(n, static_cast<Eigen::Index>(feature_cols.size()));
  Vector weights = weight_col >= 0 ? Vector(n) : Vector();
  std::vector<std::string> ids, labels;
  for (Eigen::Index r = 0; r < n; ++r) {
    const auto& row = t.rows[r];
    const long line_no = t.line_numbers[r];
    if (row.size() != t.header.size())
      throw InputError(path, line_no, row.size() > t.header.size() ? row[t.header.size()].column : 0,
                       "ragged row: expected " + std::to_string(t.header.size()) + " fields, got " +
                           std::to_string(row.size()));
    for (std::size_t c = 0; c < feature_cols.size(); ++c)
      features(r, static_cast<Eigen::Index>(c)) = parse_number(row[feature_cols[c]], path, line_no, names[c]);
    if (weight_col >= 0) {
      const double w = parse_number(row[weight_col], path, line_no, "weight");
      if (w < 0) throw InputError(path, line_no, row[weight_col].column, "negative weight " + row[weight_col].text);
      weights[r] = w;
    }
    if (id_col >= 0) ids.push_back(row[id_col].text);
    if (label_col >= 0) labels.push_back(row[label_col].text);
  }
  if (weight_col >= 0 && !(weights.sum() > 0))
    throw InputError(path, 1, t.header[weight_col].column, "all weights are zero");
  if (weight_col >= 0 && !std::isfinite(weights.sum()))
    throw InputError(path, 1, t.header[weight_col].column, "the weights sum to more than the largest double; scale them down");
  return SampleSet(std::move(features), std::move(weights), std::move(names), std::move(labels), std::move(ids));
}

std::string feature_mismatch(const SampleSet& imitator, const SampleSet& demos, const std::string& demos_source) {
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  if (sorted(demos.names()) == sorted(imitator.names())) return "";
  std::string d, i;
  for (const auto& s : demos.names()) d += (d.empty() ? "" : ",") + s;
  for (const auto& s : imitator.names()) i += (i.empty() ? "" : ",") + s;
  return "feature columns [" + i + "] differ from " + demos_source + "'s [" + d + "]";
}

SamplePair read_sample_pair(const std::string& demos_path, const std::string& imitator_path) {
  SampleSet demos = read_sample_set_csv(demos_path);
  SampleSet imitator = read_sample_set_csv(imitator_path);
  const std::string mismatch = feature_mismatch(imitator, demos, demos_path);
  if (!mismatch.empty()) throw InputError(imitator_path, 1, 0, mismatch);
  imitator = imitator.reordered(demos.names());
  return {std::move(demos), std::move(imitator)};
}

Matrix read_weights_csv(const std::string& path, const std::vector<std::string>& names) {
  const Table t = parse_table(read_content(path), path);
  std::vector<int> col_of(names.size(), -1);
  std::map<std::string, int> seen;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const auto& h = t.header[c];
    if (!seen.emplace(h.text, static_cast<int>(c)).second)
      throw InputError(path, 1, h.column, "duplicate column name '" + h.text + "'");
    bool found = false;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == h.text) {
        col_of[k] = static_cast<int>(c);
        found = true;
      }
    if (!found) throw InputError(path, 1, h.column, "column '" + h.text + "' is not a feature of the sample files");
  }
  for (std::size_t k = 0; k < names.size(); ++k)
    if (col_of[k] < 0) throw InputError(path, 1, 0, "missing feature column '" + names[k] + "'");
  Matrix thetas(static_cast<Eigen::Index>(t.rows.size()), static_cast<Eigen::Index>(names.size()));
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    if (row.size() != t.header.size())
      throw InputError(path, t.line_numbers[r], 0,
                       "ragged row: expected " + std::to_string(t.header.size()) + " fields, got " +
                           std::to_string(row.size()));
    for (std::size_t k = 0; k < names.size(); ++k) {
      const Field& f = row[col_of[k]];
      const double v = parse_number(f, path, t.line_numbers[r], names[k]);
      if (v < 0) throw InputError(path, t.line_numbers[r], f.column, "weight " + f.text + " is negative (theta must be >= 0)");
      thetas(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = v;
    }
  }
  return thetas;
}

std::string format_double(double value) {
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

namespace {
std::string quote_if_needed(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

void write_sample_set_csv(const std::string& path, const SampleSet& set) {
  std::ostringstream out;
  std::vector<std::string> header;
  if (!set.ids().empty()) header.push_back("id");
  if (set.has_labels()) header.push_back("label");
  for (const auto& n : set.names()) header.push_back(n);
  header.push_back("weight");
  for (std::size_t c = 0; c < header.size(); ++c) out << (c ? "," : "") << quote_if_needed(header[c]);
  out << "\n";
  for (int i = 0; i < set.size(); ++i) {
    bool first = true;
    auto put = [&](const std::string& s) {
      out << (first ? "" : ",") << s;
      first = false;
    };
    if (!set.ids().empty()) put(quote_if_needed(set.ids()[i]));
    if (set.has_labels()) put(quote_if_needed(set.labels()[i]));
    for (int k = 0; k < set.num_features(); ++k) put(format_double(set.features()(i, k)));
    put(format_double(set.weights()[i]));
    out << "\n";
  }
  write_file_atomic(path, out.str());
}

}  // namespace psd::io
