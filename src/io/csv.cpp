#include "psd/io/csv.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <new>
#include <sstream>
#include <string_view>

#include "psd/core/file.hpp"
#include "psd/core/error.hpp"

namespace psd::io {

namespace {

struct Field {
  std::string_view text;  // into the file's content, or into Table::unescaped for a quoted field with "" escapes
  long column;            // 1-based character column where the field starts
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

struct Table {
  std::vector<Field> header;
  std::vector<Field> fields;            // every data row's fields, one row after another
  std::vector<std::size_t> row_begin;   // row r is fields[row_begin[r], row_begin[r + 1])
  std::vector<long> line_numbers;       // file line of each row
  std::deque<std::string> unescaped;    // quoted fields with "" escapes, unescaped (stable addresses)
  std::size_t rows() const { return line_numbers.size(); }
  std::size_t row_size(std::size_t r) const { return row_begin[r + 1] - row_begin[r]; }
  const Field& at(std::size_t r, std::size_t c) const { return fields[row_begin[r] + c]; }
};

std::string_view trim_right(std::string_view s) {
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// Splits one CSV line into `out`; quoted fields may contain commas and ""
// escapes. Spaces and tabs around a field are dropped, on both sides alike.
void split_line(std::string_view line, const std::string& path, long line_no, std::vector<Field>& out,
                std::deque<std::string>& unescaped) {
  std::size_t pos = 0;
  while (true) {
    Field f{{}, static_cast<long>(pos) + 1};
    while (pos < line.size() && is_blank(line[pos])) ++pos;
    if (pos < line.size() && line[pos] == '"') {
      ++pos;
      const std::size_t start = pos;
      bool closed = false, escaped = false;
      std::string text;
      while (pos < line.size()) {
        if (line[pos] == '"') {
          if (pos + 1 < line.size() && line[pos + 1] == '"') {
            if (!escaped) text.assign(line.substr(start, pos - start));
            escaped = true;
            text += '"';
            pos += 2;
            continue;
          }
          closed = true;
          ++pos;
          break;
        }
        if (escaped) text += line[pos];
        ++pos;
      }
      if (!closed) throw InputError(path, line_no, f.column, "unterminated quoted field");
      if (escaped) {
        unescaped.push_back(std::move(text));
        f.text = unescaped.back();
      } else {
        f.text = line.substr(start, pos - 1 - start);
      }
      while (pos < line.size() && is_blank(line[pos])) ++pos;
      if (pos < line.size() && line[pos] != ',')
        throw InputError(path, line_no, static_cast<long>(pos) + 1, "unexpected text after a quoted field");
    } else {
      const std::size_t end = line.find(',', pos);
      f.text = trim_right(line.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos));
      pos = end == std::string_view::npos ? line.size() : end;
    }
    out.push_back(f);
    if (pos >= line.size()) break;
    ++pos;  // the comma
    if (pos == line.size()) {
      out.push_back({{}, static_cast<long>(pos) + 1});
      break;
    }
  }
}

// A file's bytes, read whole into a buffer that is not zero-filled first
// (a regular file: its size at the start; a pipe or /dev/stdin: in pieces).
// Read, not mapped, so that a file truncated while it is read gives fewer
// bytes, never a fault.
class FileContent {
 public:
  explicit FileContent(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(path, 0, 0, "cannot open file");
    struct stat st {};
    std::size_t capacity = 1 << 16;
    // one byte more than the file, so that the read that finds its end needs no larger buffer
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) capacity = static_cast<std::size_t>(st.st_size) + 1;
    allocate(capacity);
    while (true) {
      if (size_ == capacity_) grow();  // a pipe, or a file that grew
      const ssize_t got = ::read(fd, data_ + size_, capacity_ - size_);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) {
        ::close(fd);
        throw InputError(path, 0, 0, "read error");
      }
      if (got == 0) break;
      size_ += static_cast<std::size_t>(got);
    }
    ::close(fd);
  }
  ~FileContent() { release(); }
  FileContent(const FileContent&) = delete;
  FileContent& operator=(const FileContent&) = delete;
  std::string_view view() const { return {data_, size_}; }

 private:
  // anonymous memory with its pages made at once (MAP_POPULATE): the read
  // then copies into pages that exist instead of faulting one page at a time
  void allocate(std::size_t capacity) {
    void* p = ::mmap(nullptr, capacity, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    data_ = static_cast<char*>(p);
    capacity_ = capacity;
  }
  void grow() {
    char* old = data_;
    const std::size_t old_capacity = capacity_;
    allocate(2 * old_capacity);
    std::memcpy(data_, old, size_);
    ::munmap(old, old_capacity);
  }
  void release() {
    if (data_) ::munmap(data_, capacity_);
  }
  char* data_ = nullptr;
  std::size_t capacity_ = 0, size_ = 0;
};

// Lines end with \n, \r\n or a lone \r; a UTF-8 byte order mark before the
// header is dropped. `path` names the text in error messages. The fields
// point into `content`, which must outlive the table.
Table parse_table(std::string_view content, const std::string& path) {
  std::size_t pos = content.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  const std::string_view all = content;
  Table t;
  // room for every row's fields at once: lines x the first line's fields
  const auto lines = static_cast<std::size_t>(std::count(content.begin(), content.end(), '\n')) + 1;
  const std::size_t first_end = content.find('\n');
  const std::string_view first = content.substr(0, first_end);
  t.fields.reserve(lines * static_cast<std::size_t>(std::count(first.begin(), first.end(), ',') + 1));
  t.line_numbers.reserve(lines);
  t.row_begin.reserve(lines + 1);
  long line_no = 0;
  bool have_header = false;
  t.row_begin.push_back(0);
  while (pos < content.size()) {
    std::size_t end = pos;
    while (end < content.size() && content[end] != '\n' && content[end] != '\r') ++end;
    const std::string_view line = all.substr(pos, end - pos);
    pos = end == content.size() ? end : end + (content[end] == '\r' && end + 1 < content.size() && content[end + 1] == '\n' ? 2 : 1);
    ++line_no;
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank line
    if (!have_header) {
      split_line(line, path, line_no, t.header, t.unescaped);
      have_header = true;
      continue;
    }
    split_line(line, path, line_no, t.fields, t.unescaped);
    t.row_begin.push_back(t.fields.size());
    t.line_numbers.push_back(line_no);
  }
  if (!have_header) throw InputError(path, 0, 0, "file is empty (expected a header row)");
  if (t.line_numbers.empty()) throw InputError(path, 1, 0, "header only: no data rows");
  return t;
}

double parse_number(const Field& f, const std::string& path, long line_no, const std::string& column_name) {
  double value = 0;
  const char* begin = f.text.data();
  const char* end = begin + f.text.size();
  if (!f.text.empty() && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (f.text.empty() || ec != std::errc() || ptr != end)
    throw InputError(path, line_no, f.column, "column '" + column_name + "': '" + std::string(f.text) + "' is not a number");
  if (!std::isfinite(value))
    throw InputError(path, line_no, f.column, "column '" + column_name + "': '" + std::string(f.text) + "' is not finite");
  return value;
}

}  // namespace

namespace {
SampleSet sample_set_of(std::string_view content, const std::string& path);
}  // namespace

SampleSet read_sample_set_csv(const std::string& path) {
  const FileContent content(path);
  return sample_set_of(content.view(), path);
}

SampleSet parse_sample_set_csv(const std::string& content, const std::string& path) { return sample_set_of(content, path); }

namespace {

SampleSet sample_set_of(std::string_view content, const std::string& path) {
  const Table t = parse_table(content, path);
  int weight_col = -1, id_col = -1, label_col = -1;
  std::vector<int> feature_cols;
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const auto& h = t.header[c];
    if (h.text.empty()) throw InputError(path, 1, h.column, "empty column name in the header");
    if (!seen.emplace(std::string(h.text), static_cast<int>(c)).second)
      throw InputError(path, 1, h.column, "duplicate column name '" + std::string(h.text) + "'");
    if (h.text == "weight") weight_col = static_cast<int>(c);
    else if (h.text == "id") id_col = static_cast<int>(c);
    else if (h.text == "label") label_col = static_cast<int>(c);
    else {
      feature_cols.push_back(static_cast<int>(c));
      names.emplace_back(h.text);
    }
  }
  if (feature_cols.empty()) throw InputError(path, 1, 1, "no feature columns (K = 0): every column is weight, id or label");

  const auto n = static_cast<Eigen::Index>(t.rows());
  Matrix features(n, static_cast<Eigen::Index>(feature_cols.size()));
  Vector weights = weight_col >= 0 ? Vector(n) : Vector();
  std::vector<std::string> ids, labels;
  for (Eigen::Index r = 0; r < n; ++r) {
    const auto row = static_cast<std::size_t>(r);
    const long line_no = t.line_numbers[row];
    const std::size_t size = t.row_size(row);
    if (size != t.header.size())
      throw InputError(path, line_no, size > t.header.size() ? t.at(row, t.header.size()).column : 0,
                       "ragged row: expected " + std::to_string(t.header.size()) + " fields, got " + std::to_string(size));
    for (std::size_t c = 0; c < feature_cols.size(); ++c)
      features(r, static_cast<Eigen::Index>(c)) = parse_number(t.at(row, feature_cols[c]), path, line_no, names[c]);
    if (weight_col >= 0) {
      const Field& f = t.at(row, weight_col);
      const double w = parse_number(f, path, line_no, "weight");
      if (w < 0) throw InputError(path, line_no, f.column, "negative weight " + std::string(f.text));
      weights[r] = w;
    }
    if (id_col >= 0) ids.emplace_back(t.at(row, id_col).text);
    if (label_col >= 0) labels.emplace_back(t.at(row, label_col).text);
  }
  if (weight_col >= 0 && !(weights.sum() > 0))
    throw InputError(path, 1, t.header[weight_col].column, "all weights are zero");
  if (weight_col >= 0 && !std::isfinite(weights.sum()))
    throw InputError(path, 1, t.header[weight_col].column, "the weights sum to more than the largest double; scale them down");
  return SampleSet(std::move(features), std::move(weights), std::move(names), std::move(labels), std::move(ids));
}

}  // namespace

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
  const FileContent content(path);
  const Table t = parse_table(content.view(), path);  // its fields point into content
  std::vector<int> col_of(names.size(), -1);
  std::map<std::string, int> seen;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const auto& h = t.header[c];
    if (!seen.emplace(std::string(h.text), static_cast<int>(c)).second)
      throw InputError(path, 1, h.column, "duplicate column name '" + std::string(h.text) + "'");
    bool found = false;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == h.text) {
        col_of[k] = static_cast<int>(c);
        found = true;
      }
    if (!found) throw InputError(path, 1, h.column, "column '" + std::string(h.text) + "' is not a feature of the sample files");
  }
  for (std::size_t k = 0; k < names.size(); ++k)
    if (col_of[k] < 0) throw InputError(path, 1, 0, "missing feature column '" + names[k] + "'");
  Matrix thetas(static_cast<Eigen::Index>(t.rows()), static_cast<Eigen::Index>(names.size()));
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.row_size(r) != t.header.size())
      throw InputError(path, t.line_numbers[r], 0,
                       "ragged row: expected " + std::to_string(t.header.size()) + " fields, got " +
                           std::to_string(t.row_size(r)));
    for (std::size_t k = 0; k < names.size(); ++k) {
      const Field& f = t.at(r, col_of[k]);
      const double v = parse_number(f, path, t.line_numbers[r], names[k]);
      if (v < 0)
        throw InputError(path, t.line_numbers[r], f.column, "weight " + std::string(f.text) + " is negative (theta must be >= 0)");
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
