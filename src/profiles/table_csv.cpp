#include "profiles/table_csv.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>

namespace gimbalkit {
namespace {

const char* const kRoleNames[4] = {"motor1", "motor2", "tip", "tilt"};

// Length of the valid UTF-8 sequence starting at text[k], or 0 when it is not one.
std::size_t utf8SequenceLength(std::string_view text, std::size_t k) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char b0 = byte(k);
  if (b0 < 0x80) return 1;
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    len = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    len = 3;
    if (b0 == 0xE0) lo = 0xA0;  // no overlong forms
    if (b0 == 0xED) hi = 0x9F;  // no UTF-16 surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    len = 4;
    if (b0 == 0xF0) lo = 0x90;  // no overlong forms
    if (b0 == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (k + len > text.size()) return 0;
  if (byte(k + 1) < lo || byte(k + 1) > hi) return 0;
  for (std::size_t i = 2; i < len; ++i) {
    if (byte(k + i) < 0x80 || byte(k + i) > 0xBF) return 0;
  }
  return len;
}

std::string hexByte(unsigned char c) {
  const char* digits = "0123456789abcdef";
  return std::string("\\x") + digits[c >> 4] + digits[c & 0xF];
}

std::string trim(std::string_view s) {
  const char* ws = " \t\r\n\f\v";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return "";
  const std::size_t e = s.find_last_not_of(ws);
  return std::string(s.substr(b, e - b + 1));
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return trim(s.substr(1, s.size() - 2));
  return s;
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

// Fields of one line (comment removed, trimmed); more than kMaxTableColumns throws at `where`.
std::vector<std::string> splitFields(const std::string& line, char delim,
                                     const std::string& where) {
  std::vector<std::string> out;
  const auto add = [&](std::string field) {
    if (out.size() == kMaxTableColumns) {
      throw std::invalid_argument(where + ": more than " + std::to_string(kMaxTableColumns) +
                                  " columns in one line; a lookup table has 4 (and a few "
                                  "ignored ones)");
    }
    out.push_back(std::move(field));
  };
  if (delim == ' ') {
    std::size_t k = 0;
    while (k < line.size()) {
      while (k < line.size() && isBlank(line[k])) ++k;
      std::size_t e = k;
      while (e < line.size() && !isBlank(line[e])) ++e;
      if (e > k) add(unquote(line.substr(k, e - k)));
      k = e;
    }
    return out;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t pos = line.find(delim, start);
    add(unquote(trim(std::string_view(line).substr(start, pos - start))));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return out;
}

enum class ParseResult { kOk, kEmpty, kNotNumber, kNotFinite, kOutOfRange };

ParseResult parseNumber(const std::string& field, double& out) {
  if (field.empty()) return ParseResult::kEmpty;
  const char* b = field.data();
  const char* e = b + field.size();
  if (*b == '+') ++b;
  if (b == e) return ParseResult::kNotNumber;
  const auto r = std::from_chars(b, e, out);
  if (r.ec == std::errc::result_out_of_range) return ParseResult::kOutOfRange;
  if (r.ec != std::errc() || r.ptr != e) return ParseResult::kNotNumber;
  if (!std::isfinite(out)) return ParseResult::kNotFinite;
  return ParseResult::kOk;
}

std::string joinQuoted(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", '" : "'") + escapeForMessage(v[k]) + "'";
  return s;
}

// Column of each role given the header (may be empty: no header). Throws at `where`.
std::array<int, 4> resolveColumns(const std::vector<std::string>& header, std::size_t numFields,
                                  const std::array<TableColumn, 4>& cols,
                                  const std::string& where) {
  std::array<int, 4> idx{-1, -1, -1, -1};
  const auto& aliases = tableColumnAliases();
  if (header.empty()) {
    int numSet = 0;
    for (int r = 0; r < 4; ++r) {
      if (!cols[r].name.empty()) {
        throw std::invalid_argument(where + ": the " + std::string(kRoleNames[r]) +
                                    " column is given by name ('" + escapeForMessage(cols[r].name) +
                                    "') but the file has no header row");
      }
      if (cols[r].index >= 0) ++numSet;
    }
    if (numSet != 0 && numSet != 4) {
      throw std::invalid_argument(where +
                                  ": without a header row give the column index of all four "
                                  "roles (motor1, motor2, tip, tilt) or of none");
    }
    for (int r = 0; r < 4; ++r) idx[r] = numSet ? cols[r].index : r;
  } else {
    std::vector<std::string> norm;
    for (const auto& h : header) norm.push_back(normalizeColumnName(h));
    for (int r = 0; r < 4; ++r) {
      if (cols[r].index >= 0) {
        idx[r] = cols[r].index;
      } else if (!cols[r].name.empty()) {
        const std::string want = normalizeColumnName(cols[r].name);
        for (std::size_t c = 0; c < norm.size(); ++c) {
          if (norm[c] == want) idx[r] = static_cast<int>(c);
        }
        if (idx[r] < 0) {
          throw std::invalid_argument(where + ": the " + std::string(kRoleNames[r]) + " column '" +
                                      escapeForMessage(cols[r].name) +
                                      "' is not in the header (columns: " + joinQuoted(header) +
                                      ")");
        }
      } else {
        const std::vector<std::string>& names = aliases[static_cast<std::size_t>(r)].second;
        std::vector<int> found;
        for (std::size_t c = 0; c < norm.size(); ++c) {
          if (std::find(names.begin(), names.end(), norm[c]) != names.end()) {
            found.push_back(static_cast<int>(c));
          }
        }
        if (found.empty()) {
          throw std::invalid_argument(
              where + ": no header column is a known name for " + std::string(kRoleNames[r]) +
              " (columns: " + joinQuoted(header) + "; known names: " + joinQuoted(names) +
              "); give its column with the table's " + kRoleNames[r] + " column option");
        }
        if (found.size() > 1) {
          throw std::invalid_argument(
              where + ": header columns '" + escapeForMessage(header[found[0]]) + "' and '" +
              escapeForMessage(header[found[1]]) + "' both name " + kRoleNames[r] +
              "; choose one with the table's " + kRoleNames[r] + " column option");
        }
        idx[r] = found[0];
      }
    }
  }
  for (int r = 0; r < 4; ++r) {
    if (idx[r] >= static_cast<int>(numFields)) {
      throw std::invalid_argument(where + ": the " + std::string(kRoleNames[r]) + " column index " +
                                  std::to_string(idx[r]) + " is beyond the row's " +
                                  std::to_string(numFields) + " columns");
    }
    for (int q = 0; q < r; ++q) {
      if (idx[q] == idx[r]) {
        throw std::invalid_argument(where + ": " + std::string(kRoleNames[q]) + " and " +
                                    kRoleNames[r] + " are both column " + std::to_string(idx[r]));
      }
    }
  }
  return idx;
}

// Line ends: "\r\n" is one, a lone '\r' or '\n' is one too. Calls f(line, lineNo) per line.
template <class F>
void forEachLine(std::string_view text, F&& f) {
  std::int64_t lineNo = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + ((end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n') ? 2 : 1);
    f(line, ++lineNo);
  }
}

// Throws naming line and column of the first byte that is not UTF-8.
void requireUtf8(std::string_view text, const std::string& source) {
  const std::size_t bad = firstInvalidUtf8(text);
  if (bad == std::string_view::npos) return;
  std::int64_t lineNo = 1;
  std::size_t lineStart = 0;
  for (std::size_t k = 0; k < bad; ++k) {
    const bool crlf = text[k] == '\r' && k + 1 < text.size() && text[k + 1] == '\n';
    if (text[k] == '\n' || (text[k] == '\r' && !crlf)) {
      ++lineNo;
      lineStart = k + 1;
    }
  }
  const unsigned char c = static_cast<unsigned char>(text[bad]);
  throw std::invalid_argument(
      TableRowNames{source, true}(lineNo) + ": byte 0" + hexByte(c).substr(1) + " at column " +
      std::to_string(bad - lineStart + 1) +
      " is not UTF-8 (a Latin-1 or Windows-1252 file?); save the table as UTF-8 or ASCII");
}

}  // namespace

const char* tableRoleName(int role) { return role >= 0 && role < 4 ? kRoleNames[role] : "?"; }

std::string TableRowNames::operator()(std::int64_t line) const {
  if (fileLines) return escapeForMessage(source, 4096) + ":" + std::to_string(line);
  return "rows[" + std::to_string(line) + "]";
}

std::size_t firstInvalidUtf8(std::string_view text) {
  std::size_t k = 0;
  while (k < text.size()) {
    const std::size_t len = utf8SequenceLength(text, k);
    if (len == 0) return k;
    k += len;
  }
  return std::string_view::npos;
}

std::string escapeForMessage(std::string_view text, std::size_t maxBytes) {
  std::string out;
  std::size_t k = 0;
  while (k < text.size()) {
    if (out.size() >= maxBytes) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[k]);
    const std::size_t len = utf8SequenceLength(text, k);
    if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\n') {
      out += "\\n";
    } else if (len == 0 || c < 0x20 || c == 0x7F) {
      out += hexByte(c);
    } else {
      out.append(text.substr(k, len));
      k += len;
      continue;
    }
    ++k;
  }
  return out;
}

namespace {
bool isUtf16(std::string_view text) {
  if (text.size() < 2) return false;
  const auto b0 = static_cast<unsigned char>(text[0]), b1 = static_cast<unsigned char>(text[1]);
  return (b0 == 0xFF && b1 == 0xFE) || (b0 == 0xFE && b1 == 0xFF);
}

// One value of a data row; the message names the line, the column and its role.
void parseValue(const std::string& f, double& v, const std::string& where, int col, int role) {
  const std::string what =
      "column " + std::to_string(col + 1) + " (" + kRoleNames[role] + ")";
  switch (parseNumber(f, v)) {
    case ParseResult::kOk:
      return;
    case ParseResult::kEmpty:
      throw std::invalid_argument(where + ": " + what + " is empty");
    case ParseResult::kNotNumber:
      throw std::invalid_argument(where + ": " + what + " is not a number: '" +
                                  escapeForMessage(f) + "'");
    case ParseResult::kNotFinite:
      throw std::invalid_argument(where + ": " + what + " is '" + escapeForMessage(f) +
                                  "'; values must be finite numbers");
    case ParseResult::kOutOfRange:
      throw std::invalid_argument(where + ": " + what + " is out of the double range: '" +
                                  escapeForMessage(f) + "'");
  }
}

// The file's layout, fixed by its first non-empty line: the delimiter, the header (when that
// line has no number) and the columns of the four roles.
struct CsvLayout {
  const std::array<TableColumn, 4>& columns;
  std::vector<std::string> header{};
  std::array<int, 4> cols{};
  std::size_t numFields{0};
  char delim{0};
  bool known{false};

  // Takes the layout from the first line; true when that line is the header.
  bool take(const std::vector<std::string>& fields, const std::string& where) {
    double dummy = 0.0;
    const bool anyNumber = std::any_of(fields.begin(), fields.end(), [&](const std::string& f) {
      return parseNumber(f, dummy) == ParseResult::kOk;
    });
    numFields = fields.size();
    known = true;
    if (!anyNumber) header = fields;
    const bool indexed = std::any_of(columns.begin(), columns.end(),
                                     [](const TableColumn& c) { return c.index >= 0; });
    if (anyNumber && !indexed && numFields != 4) {
      throw std::invalid_argument(where +
                                  ": expected 4 columns (motor 1, motor 2, tip, tilt "
                                  "[deg]) in a file without a header, got " +
                                  std::to_string(numFields));
    }
    cols = resolveColumns(header, numFields, columns, where);
    return !anyNumber;
  }

  TableRow row(const std::vector<std::string>& fields, const std::string& where,
               std::int64_t lineNo) const {
    if (fields.size() != numFields) {
      throw std::invalid_argument(where + ": expected " + std::to_string(numFields) + " columns" +
                                  (header.empty() ? "" : " (as in the header)") + ", got " +
                                  std::to_string(fields.size()));
    }
    TableRow r;
    r.line = lineNo;
    for (int role = 0; role < 4; ++role) {
      const int c = cols[static_cast<std::size_t>(role)];
      parseValue(fields[static_cast<std::size_t>(c)], r.v[role], where, c, role);
    }
    return r;
  }
};
}  // namespace

std::vector<TableRow> readTableCsv(std::string_view text, const std::string& source,
                                   const std::array<TableColumn, 4>& columns) {
  const TableRowNames name{source, true};
  if (isUtf16(text)) {
    throw std::invalid_argument(name(1) +
                                ": the file is UTF-16 encoded; save it as UTF-8 (or ASCII)");
  }
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  requireUtf8(text, source);
  std::vector<TableRow> rows;
  CsvLayout layout{columns};
  std::int64_t lastLine = 0;
  forEachLine(text, [&](std::string_view raw, std::int64_t lineNo) {
    lastLine = lineNo;
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.empty()) return;
    const std::string where = name(lineNo);
    if (!layout.delim) {
      layout.delim = line.find(',') != std::string::npos   ? ','
                     : line.find(';') != std::string::npos ? ';'
                                                           : ' ';  // runs of spaces and tabs
    }
    const std::vector<std::string> fields = splitFields(line, layout.delim, where);
    if (!layout.known && layout.take(fields, where)) return;
    rows.push_back(layout.row(fields, where, lineNo));
  });
  if (rows.empty()) {
    throw std::invalid_argument(name(std::max<std::int64_t>(lastLine, 1)) +
                                ": the table has no data rows");
  }
  return rows;
}

std::string readTableFile(const std::string& path) {
  const std::string shown = escapeForMessage(path, 4096);
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw std::invalid_argument(shown + ": cannot open the lookup table file: no such file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw std::invalid_argument(shown + ": the lookup table is not a regular file (" +
                                (std::filesystem::is_directory(status) ? "a directory"
                                                                       : "a FIFO, socket or "
                                                                         "device") +
                                "); give the path of a CSV file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxTableFileBytes) {
    throw std::invalid_argument(shown + ": the lookup table file has " + std::to_string(size) +
                                " bytes; at most " + std::to_string(kMaxTableFileBytes) +
                                " are read (a 1000 x 1000 node table has about 30 MB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(shown + ": cannot open the lookup table file");
  std::string text;
  text.reserve(static_cast<std::size_t>(ec ? 0 : size));
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::invalid_argument(shown + ": reading the lookup table file failed");
  if (text.size() > kMaxTableFileBytes) {  // grew while it was read
    throw std::invalid_argument(shown + ": the lookup table file has more than " +
                                std::to_string(kMaxTableFileBytes) + " bytes");
  }
  return text;
}

const std::vector<std::pair<std::string, std::vector<std::string>>>& tableColumnAliases() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kAliases{
      {"motor1",
       {"m1", "motor1", "mot1", "motor1angle", "motorangle1", "theta1", "th1", "θ1", "stepper1",
        "stepper1angle", "actuator1", "a1", "input1"}},
      {"motor2",
       {"m2", "motor2", "mot2", "motor2angle", "motorangle2", "theta2", "th2", "θ2", "stepper2",
        "stepper2angle", "actuator2", "a2", "input2"}},
      {"tip",
       {"g1", "tip", "tipangle", "psi", "ψ", "gimbal1", "gimbal1angle", "gimbaltip",
        "gimbaltipangle", "gimbalangle1", "output1"}},
      {"tilt",
       {"g2", "tilt", "tiltangle", "phi", "φ", "ϕ", "gimbal2", "gimbal2angle", "gimbaltilt",
        "gimbaltiltangle", "gimbalangle2", "output2"}},
  };
  return kAliases;
}

std::string normalizeColumnName(const std::string& name) {
  std::string s = trim(name);
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) {
    s = s.substr(1, s.size() - 2);
  }
  std::string out;
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == ' ' || c == '_' || c == '-' || c == '.' || c == '\t') continue;
    out.push_back(c < 128 ? static_cast<char>(std::tolower(c)) : ch);
  }
  // Trailing unit: "(deg)", "[deg]", "(°)", "deg", "degree", "degrees", "°".
  for (const char* unit : {"(degrees)", "[degrees]", "(degree)", "[degree]", "(deg)", "[deg]",
                           "(°)", "[°]", "degrees", "degree", "deg", "°"}) {
    const std::string u(unit);
    if (out.size() > u.size() && out.compare(out.size() - u.size(), u.size(), u) == 0) {
      out.erase(out.size() - u.size());
      break;
    }
  }
  return out;
}

}  // namespace gimbalkit
