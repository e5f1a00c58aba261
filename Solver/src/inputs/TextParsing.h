// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal helpers shared by the network file readers: line reading with line numbers, field
// splitting and number parsing, every error as "file:line: message" (a JointMeshError).

#include "jointmesh/core/Diagnostics.h"

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace jointmesh::detail {

/// The largest file a reader accepts (1 GiB): a file is read into memory whole, so a bigger one
/// (or a device that never ends) is refused before anything is read, naming this limit.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(1) << 30;

/// `text` quoted for a message: blanks trimmed, bytes outside printable ASCII shown as '?', cut to
/// kQuoteLength characters ("'abc...' (123456 characters)"), so a huge or binary field never
/// floods the error.
constexpr std::size_t kQuoteLength = 40;
std::string Quote(const std::string& text);

/// Throws JointMeshError("path: why") unless `path` names a regular file no larger than
/// `maxBytes`: a directory, a FIFO, a device (/dev/zero) or a socket is refused at once, without
/// opening it (opening a FIFO blocks until a writer comes).
void CheckRegularFile(const std::string& path, std::uintmax_t maxBytes = kMaxFileBytes);

/// Throws JointMeshError("name:line: why").
[[noreturn]] void Fail(const std::string& name, std::size_t line, const std::string& why);

/// Reads lines, counting them and dropping a trailing '\r' (files written on Windows).
class LineReader {
 public:
  LineReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
  /// Next line; false at the end of the input. Throws on a read error.
  bool Next(std::string& line);
  /// Next line that is neither blank nor a '#' comment.
  bool NextContent(std::string& line);
  std::size_t LineNumber() const { return line_; }
  const std::string& Name() const { return name_; }
  [[noreturn]] void Fail(const std::string& why) const { detail::Fail(name_, line_, why); }

 private:
  std::istream& in_;
  std::string name_;
  std::size_t line_ = 0;
};

bool IsBlank(const std::string& text);
std::string Trim(const std::string& text);
/// Comma-separated fields, empty ones kept ("1,,2" has 3 fields, "1,2," too).
std::vector<std::string> SplitFields(const std::string& line);
/// Whitespace-separated tokens.
std::vector<std::string> SplitWhitespace(const std::string& line);

/// The whole of `text` (surrounding blanks allowed) as a finite double, else Fail naming `what`.
double ParseNumber(const std::string& text, const std::string& name, std::size_t line,
                   const std::string& what);
/// An integer written as such or as a double with no fractional part (e.g. "3" or "3.0"); an
/// integer beyond the int range (e.g. 10^12) fails as "too large", not as "not an integer".
int ParseInt(const std::string& text, const std::string& name, std::size_t line, const std::string& what);
/// True (and the value) when `text` is a number; never throws.
bool TryParseNumber(const std::string& text, double& value);
/// True when `text` is a number with an integer value that fits an int.
bool TryParseInt(const std::string& text, int& value);

/// "field 3" (1-based), the wording of the CSV readers.
inline std::string Field(std::size_t column) { return "field " + std::to_string(column + 1); }

}  // namespace jointmesh::detail
