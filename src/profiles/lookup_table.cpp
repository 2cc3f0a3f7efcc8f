#include "profiles/lookup_table.h"
#include "math/format.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gimbalkit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
// Neighbouring nodes may differ by at most this rotation [deg]: near 180 deg the short geodesic
// of slerp is not well defined.
constexpr double kMaxNeighbourRotation_deg = 150.0;
// Inverse solve: finite-difference step in cell coordinates, accepted slack outside a cell,
// iteration cap, and the largest Newton step in cell coordinates.
constexpr double kInverseFdStep = 1e-6;
constexpr double kInverseCellSlack = 1e-9;
constexpr int kInverseMaxIter = 50;
constexpr double kInverseMaxStep = 0.5;
// A cell is a candidate when the reference lies in the bounding box of its corners' images
// widened by this fraction of the box's larger side (cell edges are curved in tip/tilt).
constexpr double kCandidateMargin = 0.5;

std::string pairDeg(double a, double b) {
  return "(" + formatDouble(a) + ", " + formatDouble(b) + ") deg";
}

double wrapPi(double a) {
  double w = std::remainder(a, 2.0 * kPi);
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

void validateOptions(const LookupTableOptions& o) {
  for (int axis : {o.eulerI, o.eulerJ}) {
    if (axis < 1 || axis > 3) {
      throw std::invalid_argument("LookupTableOptions: eulerI and eulerJ must be 1, 2 or 3, got (" +
                                  std::to_string(o.eulerI) + "-" + std::to_string(o.eulerJ) + ")");
    }
  }
  if (o.eulerI == o.eulerJ) {
    throw std::invalid_argument(
        "LookupTableOptions: a two-axis (i-j) sequence needs eulerI != eulerJ, got (" +
        std::to_string(o.eulerI) + "-" + std::to_string(o.eulerJ) + ")");
  }
  const std::pair<const char*, const TableColumn*> roles[] = {
      {"motor1", &o.motor1}, {"motor2", &o.motor2}, {"tip", &o.tip}, {"tilt", &o.tilt}};
  for (const auto& [role, col] : roles) {
    if (col->index < -1) {
      throw std::invalid_argument(std::string("LookupTableOptions.") + role +
                                  ".index must be >= 0 (or -1 for unset), got " +
                                  std::to_string(col->index));
    }
    if (!col->name.empty() && col->index >= 0) {
      throw std::invalid_argument(std::string("LookupTableOptions.") + role +
                                  ": give a column name or an index, not both (got '" + col->name +
                                  "' and " + std::to_string(col->index) + ")");
    }
  }
}

// One data row, wherever it came from.
struct Row {
  double v[4]{};      // motor 1, motor 2, tip, tilt [deg]
  std::string where;  // "path:line" or "rows[k]"
};

// ---- CSV text ---------------------------------------------------------------------------------

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n\f\v";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return trim(s.substr(1, s.size() - 2));
  return s;
}

std::vector<std::string> splitFields(const std::string& line, char delim) {
  std::vector<std::string> out;
  if (delim == ' ') {
    std::istringstream is(line);
    std::string f;
    while (is >> f) out.push_back(unquote(f));
    return out;
  }
  size_t start = 0;
  while (true) {
    const size_t pos = line.find(delim, start);
    out.push_back(unquote(trim(line.substr(start, pos - start))));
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

const char* kRoleNames[4] = {"motor1", "motor2", "tip", "tilt"};

std::string joinQuoted(const std::vector<std::string>& v) {
  std::string s;
  for (size_t k = 0; k < v.size(); ++k) s += (k ? ", '" : "'") + v[k] + "'";
  return s;
}

// Column of each role given the header (may be empty: no header). Throws at `where`.
std::vector<int> resolveColumns(const std::vector<std::string>& header, size_t numFields,
                                const LookupTableOptions& o, const std::string& where) {
  const TableColumn* cols[4] = {&o.motor1, &o.motor2, &o.tip, &o.tilt};
  std::vector<int> idx(4, -1);
  const auto& aliases = tableColumnAliases();
  if (header.empty()) {
    int numSet = 0;
    for (int r = 0; r < 4; ++r) {
      if (!cols[r]->name.empty()) {
        throw std::invalid_argument(where + ": the " + std::string(kRoleNames[r]) +
                                    " column is given by name ('" + cols[r]->name +
                                    "') but the file has no header row");
      }
      if (cols[r]->index >= 0) ++numSet;
    }
    if (numSet != 0 && numSet != 4) {
      throw std::invalid_argument(where +
                                  ": without a header row give the column index of all four "
                                  "roles (motor1, motor2, tip, tilt) or of none");
    }
    for (int r = 0; r < 4; ++r) idx[r] = numSet ? cols[r]->index : r;
  } else {
    std::vector<std::string> norm;
    for (const auto& h : header) norm.push_back(normalizeColumnName(h));
    for (int r = 0; r < 4; ++r) {
      if (cols[r]->index >= 0) {
        idx[r] = cols[r]->index;
      } else if (!cols[r]->name.empty()) {
        const std::string want = normalizeColumnName(cols[r]->name);
        for (size_t c = 0; c < norm.size(); ++c) {
          if (norm[c] == want) idx[r] = static_cast<int>(c);
        }
        if (idx[r] < 0) {
          throw std::invalid_argument(
              where + ": the " + std::string(kRoleNames[r]) + " column '" + cols[r]->name +
              "' is not in the header (columns: " + joinQuoted(header) + ")");
        }
      } else {
        const std::vector<std::string>& names = aliases[static_cast<size_t>(r)].second;
        std::vector<int> found;
        for (size_t c = 0; c < norm.size(); ++c) {
          if (std::find(names.begin(), names.end(), norm[c]) != names.end()) {
            found.push_back(static_cast<int>(c));
          }
        }
        if (found.empty()) {
          throw std::invalid_argument(
              where + ": no header column is a known name for " + std::string(kRoleNames[r]) +
              " (columns: " + joinQuoted(header) + "; known names: " + joinQuoted(names) +
              "); name it in LookupTableOptions." + kRoleNames[r]);
        }
        if (found.size() > 1) {
          throw std::invalid_argument(where + ": header columns '" + header[found[0]] + "' and '" +
                                      header[found[1]] + "' both name " + kRoleNames[r] +
                                      "; choose one in LookupTableOptions." + kRoleNames[r]);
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

std::vector<Row> parseCsv(const std::string& textIn, const std::string& source,
                          const LookupTableOptions& o) {
  std::string text = textIn;
  if (text.size() >= 2 && ((static_cast<unsigned char>(text[0]) == 0xFF &&
                            static_cast<unsigned char>(text[1]) == 0xFE) ||
                           (static_cast<unsigned char>(text[0]) == 0xFE &&
                            static_cast<unsigned char>(text[1]) == 0xFF))) {
    throw std::invalid_argument(source +
                                ":1: the file is UTF-16 encoded; save it as UTF-8 (or ASCII)");
  }
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  std::vector<Row> rows;
  std::vector<std::string> header;
  std::vector<int> cols;
  size_t numFields = 0;
  char delim = 0;
  bool haveLayout = false;
  int lineNo = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find_first_of("\r\n", pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    // "\r\n" is one line end; a lone '\r' or '\n' is one too.
    pos = end + ((end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n') ? 2 : 1);
    ++lineNo;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(lineNo);
    if (!delim) {
      delim = line.find(',') != std::string::npos   ? ','
              : line.find(';') != std::string::npos ? ';'
                                                    : ' ';  // runs of spaces and tabs
    }
    const std::vector<std::string> fields = splitFields(line, delim);
    if (!haveLayout) {
      double dummy = 0.0;
      bool anyNumber = false;
      for (const auto& f : fields)
        anyNumber = anyNumber || parseNumber(f, dummy) == ParseResult::kOk;
      numFields = fields.size();
      if (!anyNumber) {
        header = fields;
        cols = resolveColumns(header, numFields, o, where);
        haveLayout = true;
        continue;
      }
      const bool indexed =
          o.motor1.index >= 0 || o.motor2.index >= 0 || o.tip.index >= 0 || o.tilt.index >= 0;
      if (!indexed && numFields != 4) {
        throw std::invalid_argument(where +
                                    ": expected 4 columns (motor 1, motor 2, tip, tilt "
                                    "[deg]) in a file without a header, got " +
                                    std::to_string(numFields));
      }
      cols = resolveColumns(header, numFields, o, where);
      haveLayout = true;
    }
    if (fields.size() != numFields) {
      throw std::invalid_argument(where + ": expected " + std::to_string(numFields) + " columns" +
                                  (header.empty() ? "" : " (as in the header)") + ", got " +
                                  std::to_string(fields.size()));
    }
    Row row;
    row.where = where;
    for (int r = 0; r < 4; ++r) {
      const std::string& f = fields[static_cast<size_t>(cols[r])];
      const std::string what = "column " + std::to_string(cols[r] + 1) + " (" + kRoleNames[r] + ")";
      switch (parseNumber(f, row.v[r])) {
        case ParseResult::kOk:
          break;
        case ParseResult::kEmpty:
          throw std::invalid_argument(where + ": " + what + " is empty");
        case ParseResult::kNotNumber:
          throw std::invalid_argument(where + ": " + what + " is not a number: '" + f + "'");
        case ParseResult::kNotFinite:
          throw std::invalid_argument(where + ": " + what + " is '" + f +
                                      "'; values must be finite numbers");
        case ParseResult::kOutOfRange:
          throw std::invalid_argument(where + ": " + what + " is out of the double range: '" + f +
                                      "'");
      }
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) {
    throw std::invalid_argument(source + ":" + std::to_string(lineNo) +
                                ": the table has no data rows");
  }
  return rows;
}

// ---- grid from rows -----------------------------------------------------------------------------

struct GridDeg {
  std::vector<double> n1, n2;
  Eigen::MatrixXd tip, tilt;
};

GridDeg gridFromRows(const std::vector<Row>& all, std::vector<std::string>& warnings) {
  // Duplicates: exact repeats are skipped with a warning, conflicting ones throw.
  std::map<std::pair<double, double>, size_t> seen;
  std::vector<const Row*> rows;
  for (size_t k = 0; k < all.size(); ++k) {
    const Row& r = all[k];
    const auto key = std::make_pair(r.v[0], r.v[1]);
    const auto it = seen.find(key);
    if (it == seen.end()) {
      seen.emplace(key, k);
      rows.push_back(&r);
      continue;
    }
    const Row& first = all[it->second];
    if (first.v[2] == r.v[2] && first.v[3] == r.v[3]) {
      warnings.push_back(r.where + ": row " + pairDeg(r.v[0], r.v[1]) + " repeats " + first.where +
                         " exactly; skipped");
      continue;
    }
    throw std::invalid_argument(r.where + ": motor angles " + pairDeg(r.v[0], r.v[1]) + " repeat " +
                                first.where +
                                " with a different tip/tilt: " + pairDeg(first.v[2], first.v[3]) +
                                " at " + first.where + ", " + pairDeg(r.v[2], r.v[3]) + " here");
  }
  if (rows.size() < 4) {
    throw std::invalid_argument(rows.back()->where +
                                ": the table needs at least 2 x 2 grid nodes, got " +
                                std::to_string(rows.size()) + " rows");
  }
  // Order: one motor is the outer loop; (outer, inner) increase strictly.
  const Row& r0 = *rows[0];
  const Row& r1 = *rows[1];
  int outer = -1;  // column of the outer-loop motor
  if (r1.v[0] == r0.v[0] && r1.v[1] > r0.v[1]) {
    outer = 0;
  } else if (r1.v[1] == r0.v[1] && r1.v[0] > r0.v[0]) {
    outer = 1;
  } else {
    throw std::invalid_argument(r1.where +
                                ": rows must be sorted (one motor as the outer loop, "
                                "both angles increasing), but " +
                                pairDeg(r1.v[0], r1.v[1]) + " follows " +
                                pairDeg(r0.v[0], r0.v[1]) + " at " + r0.where);
  }
  const int inner = 1 - outer;
  const std::string outerName = outer == 0 ? "motor 1" : "motor 2";
  for (size_t k = 1; k < rows.size(); ++k) {
    const Row& p = *rows[k - 1];
    const Row& r = *rows[k];
    const bool ok =
        r.v[outer] > p.v[outer] || (r.v[outer] == p.v[outer] && r.v[inner] > p.v[inner]);
    if (!ok) {
      throw std::invalid_argument(r.where + ": row " + pairDeg(r.v[0], r.v[1]) +
                                  " is out of order after " + pairDeg(p.v[0], p.v[1]) + " at " +
                                  p.where + ": rows must be sorted with " + outerName +
                                  " as the outer loop and both angles increasing");
    }
  }
  std::vector<double> outerNodes, innerNodes;
  for (const Row* r : rows) {
    if (outerNodes.empty() || r->v[outer] != outerNodes.back()) outerNodes.push_back(r->v[outer]);
    innerNodes.push_back(r->v[inner]);
  }
  std::sort(innerNodes.begin(), innerNodes.end());
  innerNodes.erase(std::unique(innerNodes.begin(), innerNodes.end()), innerNodes.end());
  const size_t nOut = outerNodes.size(), nIn = innerNodes.size();
  if (nOut < 2 || nIn < 2) {
    throw std::invalid_argument(rows.back()->where +
                                ": the table needs at least 2 x 2 grid nodes, got " +
                                std::to_string(outer == 0 ? nOut : nIn) + " motor 1 x " +
                                std::to_string(outer == 0 ? nIn : nOut) + " motor 2 nodes");
  }
  GridDeg g;
  g.n1 = outer == 0 ? outerNodes : innerNodes;
  g.n2 = outer == 0 ? innerNodes : outerNodes;
  g.tip.resize(static_cast<Eigen::Index>(g.n1.size()), static_cast<Eigen::Index>(g.n2.size()));
  g.tilt.resizeLike(g.tip);
  const std::string innerName = outer == 0 ? "motor 2" : "motor 1";
  for (size_t k = 0; k < nOut * nIn; ++k) {
    const double wantOut = outerNodes[k / nIn], wantIn = innerNodes[k % nIn];
    double want[2];
    want[outer] = wantOut;
    want[inner] = wantIn;
    if (k >= rows.size()) {
      throw std::invalid_argument(rows.back()->where + ": missing grid node " +
                                  pairDeg(want[0], want[1]) + " after this row (" +
                                  std::to_string(rows.size()) + " of " +
                                  std::to_string(nOut * nIn) + " nodes present)");
    }
    const Row& r = *rows[k];
    if (r.v[outer] != wantOut || r.v[inner] != wantIn) {
      throw std::invalid_argument(r.where + ": missing grid node " + pairDeg(want[0], want[1]) +
                                  " before this row " + pairDeg(r.v[0], r.v[1]) + " (every " +
                                  outerName + " angle needs a row for each of the " +
                                  std::to_string(nIn) + " " + innerName + " nodes)");
    }
    const Eigen::Index a = static_cast<Eigen::Index>(outer == 0 ? k / nIn : k % nIn);
    const Eigen::Index b = static_cast<Eigen::Index>(outer == 0 ? k % nIn : k / nIn);
    g.tip(a, b) = r.v[2];
    g.tilt(a, b) = r.v[3];
  }
  return g;
}

void checkNodes(const char* name, const std::vector<double>& n) {
  if (n.size() < 2) {
    throw std::invalid_argument(std::string(name) + " needs at least 2 nodes, got " +
                                std::to_string(n.size()));
  }
  for (size_t k = 0; k < n.size(); ++k) {
    if (!std::isfinite(n[k])) {
      throw std::invalid_argument(std::string(name) + "[" + std::to_string(k) +
                                  "] must be finite, got " + formatDouble(n[k]));
    }
    if (k > 0 && !(n[k] > n[k - 1])) {
      throw std::invalid_argument(std::string(name) + "[" + std::to_string(k) +
                                  "] = " + formatDouble(n[k]) + " must be greater than " + name +
                                  "[" + std::to_string(k - 1) + "] = " + formatDouble(n[k - 1]) +
                                  ": nodes must increase strictly");
    }
  }
}

// Winding number of the closed polygon around p; points on an edge count as inside.
bool insidePolygon(const Eigen::MatrixX2d& poly, double x, double y) {
  const Eigen::Index n = poly.rows();
  int wn = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double x0 = poly(k, 0), y0 = poly(k, 1);
    const double x1 = poly((k + 1) % n, 0), y1 = poly((k + 1) % n, 1);
    const double cross = (x1 - x0) * (y - y0) - (x - x0) * (y1 - y0);
    const double scale = std::abs(x1 - x0) + std::abs(y1 - y0);
    const bool within = std::min(x0, x1) <= x && x <= std::max(x0, x1) && std::min(y0, y1) <= y &&
                        y <= std::max(y0, y1);
    if (within && std::abs(cross) <= 1e-14 * (scale * scale + 1e-300)) return true;
    if (y0 <= y) {
      if (y1 > y && cross > 0.0) ++wn;
    } else if (y1 <= y && cross < 0.0) {
      --wn;
    }
  }
  return wn != 0;
}

}  // namespace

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

// ---- LookupTable --------------------------------------------------------------------------------

LookupTable LookupTable::fromFile(const std::string& path, const LookupTableOptions& options) {
  validateOptions(options);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the lookup table file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return fromCsvText(ss.str(), path, options);
}

LookupTable LookupTable::fromCsvText(const std::string& text, const std::string& sourceName,
                                     const LookupTableOptions& options) {
  validateOptions(options);
  LookupTable t;
  t.options_ = options;
  t.source_ = sourceName;
  const std::vector<Row> rows = parseCsv(text, sourceName, options);
  GridDeg g = gridFromRows(rows, t.warnings_);
  t.build(std::move(g.n1), std::move(g.n2), g.tip, g.tilt);
  return t;
}

LookupTable LookupTable::fromRows(const Eigen::MatrixXd& rows_deg,
                                  const LookupTableOptions& options) {
  validateOptions(options);
  if (rows_deg.cols() != 4) {
    throw std::invalid_argument(
        "rows must have 4 columns (motor 1, motor 2, tip, tilt [deg]), got " +
        std::to_string(rows_deg.cols()));
  }
  if (rows_deg.rows() == 0) throw std::invalid_argument("rows: the table has no data rows");
  std::vector<Row> rows(static_cast<size_t>(rows_deg.rows()));
  for (Eigen::Index k = 0; k < rows_deg.rows(); ++k) {
    Row& r = rows[static_cast<size_t>(k)];
    r.where = "rows[" + std::to_string(k) + "]";
    for (int c = 0; c < 4; ++c) {
      r.v[c] = rows_deg(k, c);
      if (!std::isfinite(r.v[c])) {
        throw std::invalid_argument(r.where + ": column " + std::to_string(c) + " (" +
                                    kRoleNames[c] + ") is " + formatDouble(r.v[c]) +
                                    "; values must be finite numbers");
      }
    }
  }
  LookupTable t;
  t.options_ = options;
  t.source_ = "rows";
  GridDeg g = gridFromRows(rows, t.warnings_);
  t.build(std::move(g.n1), std::move(g.n2), g.tip, g.tilt);
  return t;
}

LookupTable LookupTable::fromGrid(const std::vector<double>& motor1_deg,
                                  const std::vector<double>& motor2_deg,
                                  const Eigen::MatrixXd& tip_deg, const Eigen::MatrixXd& tilt_deg,
                                  const LookupTableOptions& options) {
  validateOptions(options);
  checkNodes("motor1_deg", motor1_deg);
  checkNodes("motor2_deg", motor2_deg);
  const auto n1 = static_cast<Eigen::Index>(motor1_deg.size());
  const auto n2 = static_cast<Eigen::Index>(motor2_deg.size());
  const std::pair<const char*, const Eigen::MatrixXd*> grids[] = {{"tip_deg", &tip_deg},
                                                                  {"tilt_deg", &tilt_deg}};
  for (const auto& [name, m] : grids) {
    if (m->rows() != n1 || m->cols() != n2) {
      throw std::invalid_argument(
          std::string(name) + " must have shape (" + std::to_string(n1) + ", " +
          std::to_string(n2) + ") = (motor 1 nodes, motor 2 nodes), got (" +
          std::to_string(m->rows()) + ", " + std::to_string(m->cols()) + ")");
    }
    for (Eigen::Index a = 0; a < n1; ++a) {
      for (Eigen::Index b = 0; b < n2; ++b) {
        if (!std::isfinite((*m)(a, b))) {
          throw std::invalid_argument(std::string(name) + "[" + std::to_string(a) + ", " +
                                      std::to_string(b) + "] must be finite, got " +
                                      formatDouble((*m)(a, b)));
        }
      }
    }
  }
  LookupTable t;
  t.options_ = options;
  t.source_ = "grid";
  t.build(motor1_deg, motor2_deg, tip_deg, tilt_deg);
  return t;
}

void LookupTable::build(std::vector<double> nodes1_deg, std::vector<double> nodes2_deg,
                        const Eigen::MatrixXd& tip_deg, const Eigen::MatrixXd& tilt_deg) {
  const auto n1 = static_cast<Eigen::Index>(nodes1_deg.size());
  const auto n2 = static_cast<Eigen::Index>(nodes2_deg.size());
  nodes1_.resize(nodes1_deg.size());
  nodes2_.resize(nodes2_deg.size());
  for (size_t k = 0; k < nodes1_deg.size(); ++k) nodes1_[k] = nodes1_deg[k] * kDegToRad;
  for (size_t k = 0; k < nodes2_deg.size(); ++k) nodes2_[k] = nodes2_deg[k] * kDegToRad;
  tip_ = tip_deg * kDegToRad;
  tilt_ = tilt_deg * kDegToRad;
  dcm_.resize(static_cast<size_t>(n1 * n2));
  for (Eigen::Index a = 0; a < n1; ++a) {
    for (Eigen::Index b = 0; b < n2; ++b) {
      dcm_[static_cast<size_t>(a * n2 + b)] =
          euler2ToDcm(options_.eulerI, options_.eulerJ, tip_(a, b), tilt_(a, b));
    }
  }
  // Neighbouring attitudes must be well within pi of each other for slerp's short geodesic.
  const double maxRot = kMaxNeighbourRotation_deg * kDegToRad;
  for (Eigen::Index a = 0; a < n1; ++a) {
    for (Eigen::Index b = 0; b < n2; ++b) {
      for (const auto& [da, db] : {std::pair<int, int>{1, 0}, std::pair<int, int>{0, 1}}) {
        if (a + da >= n1 || b + db >= n2) continue;
        const Mat3& c0 = dcm_[static_cast<size_t>(a * n2 + b)];
        const Mat3& c1 = dcm_[static_cast<size_t>((a + da) * n2 + b + db)];
        const double rot = dcmToPrv(Mat3(c1 * c0.transpose())).norm();
        if (rot > maxRot) {
          throw std::invalid_argument(
              source_ + ": nodes " +
              pairDeg(nodes1_deg[static_cast<size_t>(a)], nodes2_deg[static_cast<size_t>(b)]) +
              " and " +
              pairDeg(nodes1_deg[static_cast<size_t>(a + da)],
                      nodes2_deg[static_cast<size_t>(b + db)]) +
              " differ by a rotation of " + formatDouble(rot / kDegToRad) +
              " deg; neighbouring nodes may differ by at most " +
              formatDouble(kMaxNeighbourRotation_deg) + " deg for the interpolation to be defined");
        }
      }
    }
  }
}

const Mat3& LookupTable::nodeDcm(int a, int b) const {
  const int n1 = static_cast<int>(nodes1_.size()), n2 = static_cast<int>(nodes2_.size());
  if (a < 0 || a >= n1 || b < 0 || b >= n2) {
    throw std::invalid_argument("nodeDcm: node (" + std::to_string(a) + ", " + std::to_string(b) +
                                ") is outside the grid [0, " + std::to_string(n1 - 1) + "] x [0, " +
                                std::to_string(n2 - 1) + "]");
  }
  return dcm_[static_cast<size_t>(a * n2 + b)];
}

void LookupTable::locate(const std::vector<double>& nodes, double theta, bool clamp,
                         const char* what, int& cell, double& u) const {
  const double lo = nodes.front(), hi = nodes.back();
  if (!std::isfinite(theta)) {
    throw std::invalid_argument(std::string(what) + " must be finite, got " + formatDouble(theta));
  }
  if (theta < lo || theta > hi) {
    const bool nearEdge = theta >= lo - kTableEdgeTol && theta <= hi + kTableEdgeTol;
    if (!clamp && !nearEdge) {
      throw std::invalid_argument(
          std::string(what) + " = " + formatDouble(theta) + " rad (" +
          formatDouble(theta / kDegToRad) + " deg) lies outside the table's range [" +
          formatDouble(lo / kDegToRad) + ", " + formatDouble(hi / kDegToRad) + "] deg (" + source_ +
          "); the table clamps only when built with clamp");
    }
    theta = theta < lo ? lo : hi;
  }
  const int n = static_cast<int>(nodes.size());
  cell = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), theta) - nodes.begin()) - 1;
  if (cell >= n - 1) {
    cell = n - 2;
    u = 1.0;
    return;
  }
  const double x0 = nodes[static_cast<size_t>(cell)], x1 = nodes[static_cast<size_t>(cell + 1)];
  u = theta == x0 ? 0.0 : (theta - x0) / (x1 - x0);
}

Mat3 LookupTable::cellDcm(int a, int b, double u1, double u2) const {
  const int n1 = static_cast<int>(nodes1_.size()), n2 = static_cast<int>(nodes2_.size());
  if (a < 0 || a >= n1 - 1 || b < 0 || b >= n2 - 1) {
    throw std::invalid_argument("cellDcm: cell (" + std::to_string(a) + ", " + std::to_string(b) +
                                ") is outside [0, " + std::to_string(n1 - 2) + "] x [0, " +
                                std::to_string(n2 - 2) + "]");
  }
  const Mat3& c00 = dcm_[static_cast<size_t>(a * n2 + b)];
  const Mat3& c10 = dcm_[static_cast<size_t>((a + 1) * n2 + b)];
  if (u2 == 0.0) return slerp(c00, c10, u1);
  const Mat3& c01 = dcm_[static_cast<size_t>(a * n2 + b + 1)];
  if (u1 == 0.0) return slerp(c00, c01, u2);
  const Mat3& c11 = dcm_[static_cast<size_t>((a + 1) * n2 + b + 1)];
  return slerp(slerp(c00, c10, u1), slerp(c01, c11, u1), u2);
}

Mat3 LookupTable::dcm(double theta1, double theta2, bool clamp) const {
  int a = 0, b = 0;
  double u1 = 0.0, u2 = 0.0;
  locate(nodes1_, theta1, clamp || options_.clamp, "theta1", a, u1);
  locate(nodes2_, theta2, clamp || options_.clamp, "theta2", b, u2);
  return cellDcm(a, b, u1, u2);
}

Mat3 LookupTable::dcm(double theta1, double theta2) const { return dcm(theta1, theta2, false); }

Vec3 LookupTable::mrp(double theta1, double theta2) const { return dcmToMrp(dcm(theta1, theta2)); }

Vec2 LookupTable::tipTilt(double theta1, double theta2) const {
  return tipTilt(theta1, theta2, false);
}

Vec2 LookupTable::tipTilt(double theta1, double theta2, bool clamp) const {
  int a = 0, b = 0;
  double u1 = 0.0, u2 = 0.0;
  locate(nodes1_, theta1, clamp || options_.clamp, "theta1", a, u1);
  locate(nodes2_, theta2, clamp || options_.clamp, "theta2", b, u2);
  if ((u1 == 0.0 || u1 == 1.0) && (u2 == 0.0 || u2 == 1.0)) {
    const Eigen::Index na = a + (u1 == 1.0 ? 1 : 0), nb = b + (u2 == 1.0 ? 1 : 0);
    return Vec2(tip_(na, nb), tilt_(na, nb));
  }
  return dcmToEuler2(options_.eulerI, options_.eulerJ, cellDcm(a, b, u1, u2));
}

bool LookupTable::contains(double theta1, double theta2) const {
  return std::isfinite(theta1) && std::isfinite(theta2) &&
         theta1 >= nodes1_.front() - kTableEdgeTol && theta1 <= nodes1_.back() + kTableEdgeTol &&
         theta2 >= nodes2_.front() - kTableEdgeTol && theta2 <= nodes2_.back() + kTableEdgeTol;
}

Eigen::MatrixX2d LookupTable::reachableBoundary() const {
  const Eigen::Index n1 = static_cast<Eigen::Index>(nodes1_.size());
  const Eigen::Index n2 = static_cast<Eigen::Index>(nodes2_.size());
  std::vector<std::pair<Eigen::Index, Eigen::Index>> ring;
  for (Eigen::Index a = 0; a < n1; ++a) ring.emplace_back(a, 0);
  for (Eigen::Index b = 1; b < n2; ++b) ring.emplace_back(n1 - 1, b);
  for (Eigen::Index a = n1 - 2; a >= 0; --a) ring.emplace_back(a, n2 - 1);
  for (Eigen::Index b = n2 - 2; b >= 1; --b) ring.emplace_back(0, b);
  Eigen::MatrixX2d poly(static_cast<Eigen::Index>(ring.size()), 2);
  for (size_t k = 0; k < ring.size(); ++k) {
    poly(static_cast<Eigen::Index>(k), 0) = tip_(ring[k].first, ring[k].second);
    poly(static_cast<Eigen::Index>(k), 1) = tilt_(ring[k].first, ring[k].second);
  }
  return poly;
}

bool LookupTable::inReachableSet(double tip, double tilt) const {
  if (!std::isfinite(tip) || !std::isfinite(tilt)) {
    throw std::invalid_argument("inReachableSet: tip and tilt must be finite, got (" +
                                formatDouble(tip) + ", " + formatDouble(tilt) + ")");
  }
  return insidePolygon(reachableBoundary(), tip, tilt);
}

// ---- inverse ------------------------------------------------------------------------------------

namespace {

Vec2 cellTipTilt(const LookupTable& t, int a, int b, double u1, double u2) {
  return dcmToEuler2(t.eulerI(), t.eulerJ(), t.cellDcm(a, b, u1, u2));
}

// Newton in cell (a, b); true with u when it converges inside the cell.
bool solveInCell(const LookupTable& t, int a, int b, const Vec2& ref, Vec2& u) {
  u = Vec2(0.5, 0.5);
  for (int it = 0; it < kInverseMaxIter; ++it) {
    Vec2 f = cellTipTilt(t, a, b, u(0), u(1)) - ref;
    f(0) = wrapPi(f(0));
    f(1) = wrapPi(f(1));
    if (f.cwiseAbs().maxCoeff() <= 0.01 * kInverseTol) break;
    Eigen::Matrix2d jac;
    for (int c = 0; c < 2; ++c) {
      Vec2 up = u, um = u;
      up(c) += kInverseFdStep;
      um(c) -= kInverseFdStep;
      Vec2 d = cellTipTilt(t, a, b, up(0), up(1)) - cellTipTilt(t, a, b, um(0), um(1));
      d(0) = wrapPi(d(0));
      d(1) = wrapPi(d(1));
      jac.col(c) = d / (2.0 * kInverseFdStep);
    }
    const double det = jac.determinant();
    if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) return false;
    Vec2 du = -jac.inverse() * f;
    const double big = du.cwiseAbs().maxCoeff();
    if (big > kInverseMaxStep) du *= kInverseMaxStep / big;
    u += du;
    // Far outside the cell: the solution (if any) belongs to another cell.
    if (u.minCoeff() < -1.0 || u.maxCoeff() > 2.0) return false;
    if (big < 1e-15) break;
  }
  Vec2 f = cellTipTilt(t, a, b, u(0), u(1)) - ref;
  f(0) = wrapPi(f(0));
  f(1) = wrapPi(f(1));
  const bool inside = u.minCoeff() >= -kInverseCellSlack && u.maxCoeff() <= 1.0 + kInverseCellSlack;
  if (!inside || f.cwiseAbs().maxCoeff() > kInverseTol) return false;
  u = u.cwiseMax(0.0).cwiseMin(1.0);
  return true;
}

}  // namespace

Vec2 motorAnglesForTipTilt(const LookupTable& table, double tipRef_rad, double tiltRef_rad,
                           double theta1_0_rad, double theta2_0_rad) {
  if (!std::isfinite(tipRef_rad) || !std::isfinite(tiltRef_rad)) {
    throw std::invalid_argument("tip/tilt reference must be finite, got (" +
                                formatDouble(tipRef_rad) + ", " + formatDouble(tiltRef_rad) +
                                ") rad");
  }
  if (!std::isfinite(theta1_0_rad) || !std::isfinite(theta2_0_rad)) {
    throw std::invalid_argument("initial motor angles must be finite, got (" +
                                formatDouble(theta1_0_rad) + ", " + formatDouble(theta2_0_rad) +
                                ") rad");
  }
  const Vec2 ref(tipRef_rad, tiltRef_rad);
  const auto& n1 = table.motor1Nodes();
  const auto& n2 = table.motor2Nodes();
  const Eigen::MatrixXd& tip = table.tipGrid();
  const Eigen::MatrixXd& tilt = table.tiltGrid();
  bool found = false;
  Vec2 best = Vec2::Zero();
  double bestCost = std::numeric_limits<double>::infinity();
  for (int a = 0; a + 1 < static_cast<int>(n1.size()); ++a) {
    for (int b = 0; b + 1 < static_cast<int>(n2.size()); ++b) {
      double lo[2] = {std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
      double hi[2] = {-lo[0], -lo[1]};
      for (int da = 0; da < 2; ++da) {
        for (int db = 0; db < 2; ++db) {
          const double v[2] = {tip(a + da, b + db), tilt(a + da, b + db)};
          for (int c = 0; c < 2; ++c) {
            lo[c] = std::min(lo[c], v[c]);
            hi[c] = std::max(hi[c], v[c]);
          }
        }
      }
      const double margin = kCandidateMargin * std::max(hi[0] - lo[0], hi[1] - lo[1]) + 1e-12;
      if (ref(0) < lo[0] - margin || ref(0) > hi[0] + margin || ref(1) < lo[1] - margin ||
          ref(1) > hi[1] + margin) {
        continue;
      }
      Vec2 u;
      if (!solveInCell(table, a, b, ref, u)) continue;
      const double t1 = n1[static_cast<size_t>(a)] +
                        u(0) * (n1[static_cast<size_t>(a + 1)] - n1[static_cast<size_t>(a)]);
      const double t2 = n2[static_cast<size_t>(b)] +
                        u(1) * (n2[static_cast<size_t>(b + 1)] - n2[static_cast<size_t>(b)]);
      const double cost = std::abs(t1 - theta1_0_rad) + std::abs(t2 - theta2_0_rad);
      if (cost < bestCost) {
        bestCost = cost;
        best = Vec2(t1, t2);
        found = true;
      }
    }
  }
  if (!found) {
    const bool inPoly = table.inReachableSet(tipRef_rad, tiltRef_rad);
    throw std::invalid_argument(
        "tip/tilt reference " + pairDeg(tipRef_rad / kDegToRad, tiltRef_rad / kDegToRad) +
        " lies outside the reachable set of the lookup table " + table.source() +
        (inPoly ? " (inside its boundary polygon but not reached by the interpolated table)"
                : " (outside its boundary polygon of outer nodes)"));
  }
  return best;
}

StepCountSolution stepCountsForTipTilt(const LookupTable& table, double tipRef_rad,
                                       double tiltRef_rad, double theta1_0_rad, double theta2_0_rad,
                                       double stepAngle_rad) {
  if (!(stepAngle_rad > 0.0) || !std::isfinite(stepAngle_rad)) {
    throw std::invalid_argument("stepAngle_rad must be finite and > 0, got " +
                                formatDouble(stepAngle_rad));
  }
  const Vec2 thetaRef =
      motorAnglesForTipTilt(table, tipRef_rad, tiltRef_rad, theta1_0_rad, theta2_0_rad);
  StepCountSolution s;
  s.theta1Ref = thetaRef(0);
  s.theta2Ref = thetaRef(1);
  const std::vector<double>* nodes[2] = {&table.motor1Nodes(), &table.motor2Nodes()};
  const double start[2] = {theta1_0_rad, theta2_0_rad};
  int steps[2] = {0, 0};
  double fin[2] = {0.0, 0.0};
  for (int m = 0; m < 2; ++m) {
    const double n = std::round((thetaRef(m) - start[m]) / stepAngle_rad);
    if (std::abs(n) > static_cast<double>(std::numeric_limits<int>::max() - 2)) {
      throw std::invalid_argument("motor " + std::to_string(m + 1) + " would need " +
                                  formatDouble(n) + " steps of " + formatDouble(stepAngle_rad) +
                                  " rad: more than an int holds");
    }
    int k = static_cast<int>(n);
    const double lo = nodes[m]->front() - kTableEdgeTol, hi = nodes[m]->back() + kTableEdgeTol;
    double f = start[m] + k * stepAngle_rad;
    if (f > hi) --k;
    if (f < lo) ++k;
    f = start[m] + k * stepAngle_rad;
    if (f > hi || f < lo) {
      throw std::invalid_argument(
          "motor " + std::to_string(m + 1) + " cannot reach " + formatDouble(thetaRef(m)) +
          " rad in whole steps of " + formatDouble(stepAngle_rad) + " rad from " +
          formatDouble(start[m]) + " rad without leaving the table's range");
    }
    steps[m] = k;
    fin[m] = f;
  }
  s.steps1 = steps[0];
  s.steps2 = steps[1];
  s.theta1Final = fin[0];
  s.theta2Final = fin[1];
  const Vec2 reached = table.tipTilt(std::clamp(fin[0], nodes[0]->front(), nodes[0]->back()),
                                     std::clamp(fin[1], nodes[1]->front(), nodes[1]->back()));
  s.tipReached = reached(0);
  s.tiltReached = reached(1);
  s.tipResidual = wrapPi(reached(0) - tipRef_rad);
  s.tiltResidual = wrapPi(reached(1) - tiltRef_rad);
  const Mat3 ref = euler2ToDcm(table.eulerI(), table.eulerJ(), tipRef_rad, tiltRef_rad);
  const Mat3 got = euler2ToDcm(table.eulerI(), table.eulerJ(), reached(0), reached(1));
  s.pointingResidual = dcmToPrv(Mat3(got * ref.transpose())).norm();
  return s;
}

}  // namespace gimbalkit
