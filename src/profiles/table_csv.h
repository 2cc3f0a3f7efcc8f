// CSV reader of motor-to-gimbal lookup tables: text in, numbered rows (motor 1, motor 2, tip,
// tilt [deg]) out. It knows nothing of grids or attitudes; lookup_table.h builds the table.
//
// Format (docs/gimbal.md): UTF-8 (a byte-order mark is skipped; any other byte sequence that is
// not UTF-8 is an error naming the line and column), LF, CRLF or CR line ends, '#' starts a
// comment, blank lines are ignored, the delimiter is ',' if the first data or header line has
// one, else ';' if it has one, else runs of spaces and tabs. An optional header row names the
// columns (aliases of tableColumnAliases() after normalizeColumnName()), or the columns are
// chosen by TableColumn; without a header the columns are motor 1, motor 2, tip, tilt. Every
// defect throws std::invalid_argument("<source>:<line>: ..."); text quoted from the file is
// escaped (escapeForMessage) so that a message is always printable UTF-8.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gimbalkit {

//! Which column of a file holds a role: by header name (case-insensitive, normalised like the
//! aliases) or by 0-based index. Neither set: found through the aliases (or column order).
struct TableColumn {
  std::string name{};
  int index{-1};
  bool isSet() const { return !name.empty() || index >= 0; }
};

//! The four roles of a table's columns, in the order of TableRow::v.
enum TableRole : int { kRoleMotor1 = 0, kRoleMotor2 = 1, kRoleTip = 2, kRoleTilt = 3 };
//! "motor1", "motor2", "tip", "tilt".
const char* tableRoleName(int role);

//! One data row: the four values [deg] and the row's number, a 1-based file line (CSV text) or
//! a 0-based row index (arrays); TableRowNames turns it into "<source>:<line>" or "rows[k]".
struct TableRow {
  double v[4]{};
  std::int64_t line{0};
};

//! Names rows in messages: "<source>:<line>" for a file (source escaped), "rows[<k>]" for an
//! array of rows.
struct TableRowNames {
  std::string source{};
  bool fileLines{true};
  std::string operator()(std::int64_t line) const;
};

//! Largest table file fromFile reads [bytes] and most columns a line may have: a larger input
//! is refused with its size instead of exhausting memory.
constexpr std::uint64_t kMaxTableFileBytes = 256ull << 20;
constexpr std::size_t kMaxTableColumns = 1000;

//! Rows of CSV `text`; `source` names the text in messages.
std::vector<TableRow> readTableCsv(std::string_view text, const std::string& source,
                                   const std::array<TableColumn, 4>& columns);
//! Contents of the file at `path`: refuses what is not a regular file (a directory, a FIFO that
//! would block, a device) and files above kMaxTableFileBytes, naming the path.
std::string readTableFile(const std::string& path);

//! Normalised aliases accepted in a header for the roles "motor1", "motor2", "tip", "tilt".
const std::vector<std::pair<std::string, std::vector<std::string>>>& tableColumnAliases();
//! The normalisation applied to header names and aliases (lower case; spaces, '_', '-', '.',
//! quotes and a trailing unit "deg", "degree(s)", "(deg)", "[deg]", "(°)" removed).
std::string normalizeColumnName(const std::string& name);

//! `text` made safe to quote in a message: valid UTF-8 sequences are kept, control characters
//! become \t, \r, \n or \xHH, bytes that are not UTF-8 become \xHH; text beyond maxBytes bytes
//! is cut and "..." appended.
std::string escapeForMessage(std::string_view text, std::size_t maxBytes = 80);
//! Byte offset of the first byte of `text` that does not begin or continue a valid UTF-8
//! sequence (overlong forms, surrogates and code points above U+10FFFF are invalid), or npos.
std::size_t firstInvalidUtf8(std::string_view text);

}  // namespace gimbalkit
