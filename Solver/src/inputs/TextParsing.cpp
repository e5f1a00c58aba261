// SPDX-License-Identifier: GPL-3.0-or-later
#include "inputs/TextParsing.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

namespace jointmesh::detail {

std::string Quote(const std::string& text) {
  const std::string t = Trim(text);
  std::string shown;
  for (std::size_t i = 0; i < t.size() && i < kQuoteLength; ++i) {
    const unsigned char c = static_cast<unsigned char>(t[i]);
    shown += c >= 32 && c < 127 ? static_cast<char>(c) : '?';
  }
  if (t.size() <= kQuoteLength) return "'" + shown + "'";
  return "'" + shown + "...' (" + std::to_string(t.size()) + " characters)";
}

void CheckRegularFile(const std::string& path, std::uintmax_t maxBytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || st.type() == fs::file_type::not_found)
    throw JointMeshError(path + ": cannot open file (no such file)");
  if (st.type() == fs::file_type::directory) throw JointMeshError(path + ": is a directory, not a file");
  if (st.type() != fs::file_type::regular) {
    const char* kind = st.type() == fs::file_type::fifo        ? "a FIFO (named pipe)"
                       : st.type() == fs::file_type::character ? "a character device"
                       : st.type() == fs::file_type::block     ? "a block device"
                       : st.type() == fs::file_type::socket    ? "a socket"
                                                               : "not a regular file";
    throw JointMeshError(path + ": is " + std::string(kind) + ": a network is read from regular files only");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > maxBytes) {
    throw JointMeshError(path + ": the file has " + std::to_string(size) +
                         " bytes, above the readers' limit of " + std::to_string(maxBytes) +
                         " bytes (kMaxFileBytes, 1 GiB)");
  }
}

void Fail(const std::string& name, std::size_t line, const std::string& why) {
  throw JointMeshError(name + ":" + std::to_string(line) + ": " + why);
}

bool LineReader::Next(std::string& line) {
  if (!std::getline(in_, line)) {
    if (in_.bad()) detail::Fail(name_, line_ + 1, "read error");
    return false;
  }
  ++line_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  // A UTF-8 byte order mark (spreadsheet exports) is not content.
  if (line_ == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
  return true;
}

bool LineReader::NextContent(std::string& line) {
  while (Next(line)) {
    const std::size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] != '#') return true;
  }
  return false;
}

bool IsBlank(const std::string& text) { return text.find_first_not_of(" \t\r") == std::string::npos; }

std::string Trim(const std::string& text) {
  const std::size_t b = text.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const std::size_t e = text.find_last_not_of(" \t\r");
  return text.substr(b, e - b + 1);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::vector<std::string> SplitWhitespace(const std::string& line) {
  std::vector<std::string> tokens;
  std::istringstream s(line);
  std::string t;
  while (s >> t) tokens.push_back(t);
  return tokens;
}

bool TryParseNumber(const std::string& text, double& value) {
  const char* begin = text.c_str();
  while (*begin == ' ' || *begin == '\t') ++begin;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  // ERANGE: an overflow gives inf (refused below); an underflow gives the nearest subnormal or 0,
  // which is kept (1e-312 is a coordinate of 0 to within any tolerance).
  if (end == begin) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  // strtod accepts "nan" and "inf": a coordinate or property must be finite.
  return *end == '\0' && std::isfinite(value);
}

bool TryParseInt(const std::string& text, int& value) {
  double v = 0;
  if (!TryParseNumber(text, v)) return false;
  if (v != std::floor(v) || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    return false;
  value = static_cast<int>(v);
  return true;
}

double ParseNumber(const std::string& text, const std::string& name, std::size_t line,
                   const std::string& what) {
  double v = 0;
  if (TryParseNumber(text, v)) return v;
  // strtod reads "nan", "inf" and 1e999 (as inf): say why such a number is refused.
  const std::string t = Trim(text);
  char* end = nullptr;
  const double raw = t.empty() ? 0.0 : std::strtod(t.c_str(), &end);
  if (!t.empty() && end && *end == '\0' && !std::isfinite(raw))
    Fail(name, line, what + " is not finite: " + Quote(text));
  Fail(name, line, what + " is not a number: " + Quote(text));
  return v;
}

int ParseInt(const std::string& text, const std::string& name, std::size_t line, const std::string& what) {
  const double v = ParseNumber(text, name, line, what);
  int i = 0;
  if (TryParseInt(text, i)) return i;
  if (v == std::floor(v)) {
    Fail(name, line,
         what + " is too large: " + Quote(text) + " (an integer from " +
             std::to_string(std::numeric_limits<int>::min()) + " to " +
             std::to_string(std::numeric_limits<int>::max()) + ")");
  }
  Fail(name, line, what + " is not an integer: " + Quote(text));
}

}  // namespace jointmesh::detail
