#include "psd/core/error.hpp"

namespace psd {

namespace {
std::string format_location(const std::string& file, long line, long column, const std::string& message) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (column > 0) out += ":" + std::to_string(column);
  return out + ": " + message;
}
}  // namespace

InputError::InputError(std::string file, long line, long column, const std::string& message)
    : std::runtime_error(format_location(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column) {}

OutputError::OutputError(std::string file, const std::string& message)
    : std::runtime_error(file.empty() ? message : file + ": " + message), file_(std::move(file)) {}

}  // namespace psd
