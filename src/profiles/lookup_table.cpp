#include "profiles/lookup_table.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "math/format.h"

namespace gimbalkit {

// Node values [deg] of a table and how its nodes are named in messages: by the line (or rows[k]
// index) each node came from, or, without lines, as "grid node [a, b]".
struct TableGridDeg {
  std::vector<double> n1{}, n2{};
  Eigen::MatrixXd tip{}, tilt{};      // [deg] (motor 1 node, motor 2 node)
  std::vector<std::int64_t> lines{};  // per node, index a * n2 + b; empty: no lines
  TableRowNames names{};

  std::string where(Eigen::Index a, Eigen::Index b) const {
    if (lines.empty()) return "grid node [" + std::to_string(a) + ", " + std::to_string(b) + "]";
    return names(lines[static_cast<std::size_t>(a * static_cast<Eigen::Index>(n2.size()) + b)]);
  }
};

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
// Neighbouring nodes may differ by at most this rotation [deg]: near 180 deg the short geodesic
// of slerp is not well defined.
constexpr double kMaxNeighbourRotation_deg = 150.0;

std::string pairDeg(double a, double b) {
  return "(" + formatDouble(a) + ", " + formatDouble(b) + ") deg";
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
                                  ": give a column name or an index, not both (got '" +
                                  escapeForMessage(col->name) + "' and " +
                                  std::to_string(col->index) + ")");
    }
  }
}

// Tip and tilt within +-kTableAngleLimit_deg; `where` names the value.
void checkAngle(double deg, const std::string& where) {
  if (!(std::abs(deg) <= kTableAngleLimit_deg)) {
    throw std::invalid_argument(where + " = " + formatDouble(deg) + " deg is outside [-" +
                                formatDouble(kTableAngleLimit_deg) + ", " +
                                formatDouble(kTableAngleLimit_deg) +
                                "] deg (a dropped decimal point or a value in another unit?)");
  }
}

// ---- grid from rows -----------------------------------------------------------------------------

// Exactly repeated rows are dropped (one warning for all of them); a repeat with other values
// throws. Returns the remaining rows in file order.
std::vector<const TableRow*> dropRepeats(const std::vector<TableRow>& all,
                                         const TableRowNames& name,
                                         std::vector<std::string>& warnings) {
  std::map<std::pair<double, double>, std::size_t> seen;
  std::vector<const TableRow*> rows;
  rows.reserve(all.size());
  std::string first;
  std::size_t repeats = 0;
  std::int64_t lastRepeat = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const TableRow& r = all[k];
    const auto [it, inserted] = seen.emplace(std::make_pair(r.v[0], r.v[1]), k);
    if (inserted) {
      rows.push_back(&r);
      continue;
    }
    const TableRow& orig = all[it->second];
    if (orig.v[2] != r.v[2] || orig.v[3] != r.v[3]) {
      throw std::invalid_argument(
          name(r.line) + ": motor angles " + pairDeg(r.v[0], r.v[1]) + " repeat " +
          name(orig.line) + " with a different tip/tilt: " + pairDeg(orig.v[2], orig.v[3]) +
          " at " + name(orig.line) + ", " + pairDeg(r.v[2], r.v[3]) + " here");
    }
    if (repeats++ == 0) {
      first = name(r.line) + ": row " + pairDeg(r.v[0], r.v[1]) + " repeats " + name(orig.line) +
              " exactly; skipped";
    }
    lastRepeat = r.line;
  }
  if (repeats > 1) {
    first += " (" + std::to_string(repeats - 1) + " more exactly repeated row" +
             (repeats > 2 ? "s" : "") + ", skipped too, the last at " + name(lastRepeat) + ")";
  }
  if (repeats > 0) warnings.push_back(first);
  return rows;
}

// The column of the outer-loop motor from the first two rows (one motor is the outer loop).
int outerColumn(const std::vector<const TableRow*>& rows, const TableRowNames& name) {
  const TableRow& r0 = *rows[0];
  const TableRow& r1 = *rows[1];
  if (r1.v[0] == r0.v[0] && r1.v[1] > r0.v[1]) return 0;
  if (r1.v[1] == r0.v[1] && r1.v[0] > r0.v[0]) return 1;
  throw std::invalid_argument(name(r1.line) +
                              ": rows must be sorted (one motor as the outer loop, "
                              "both angles increasing), but " +
                              pairDeg(r1.v[0], r1.v[1]) + " follows " +
                              pairDeg(r0.v[0], r0.v[1]) + " at " + name(r0.line));
}

// (outer, inner) increase strictly from row to row.
void requireSorted(const std::vector<const TableRow*>& rows, int outer,
                   const TableRowNames& name) {
  const int inner = 1 - outer;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const TableRow& p = *rows[k - 1];
    const TableRow& r = *rows[k];
    const bool ok =
        r.v[outer] > p.v[outer] || (r.v[outer] == p.v[outer] && r.v[inner] > p.v[inner]);
    if (!ok) {
      throw std::invalid_argument(name(r.line) + ": row " + pairDeg(r.v[0], r.v[1]) +
                                  " is out of order after " + pairDeg(p.v[0], p.v[1]) + " at " +
                                  name(p.line) + ": rows must be sorted with " +
                                  (outer == 0 ? "motor 1" : "motor 2") +
                                  " as the outer loop and both angles increasing");
    }
  }
}

struct GridNodes {
  std::vector<double> outer, inner;
};

GridNodes gridNodes(const std::vector<const TableRow*>& rows, int outer,
                    const TableRowNames& name) {
  GridNodes n;
  for (const TableRow* r : rows) {
    if (n.outer.empty() || r->v[outer] != n.outer.back()) n.outer.push_back(r->v[outer]);
    n.inner.push_back(r->v[1 - outer]);
  }
  std::sort(n.inner.begin(), n.inner.end());
  n.inner.erase(std::unique(n.inner.begin(), n.inner.end()), n.inner.end());
  const std::size_t nOut = n.outer.size(), nIn = n.inner.size();
  if (nOut < 2 || nIn < 2) {
    throw std::invalid_argument(name(rows.back()->line) +
                                ": the table needs at least 2 x 2 grid nodes, got " +
                                std::to_string(outer == 0 ? nOut : nIn) + " motor 1 x " +
                                std::to_string(outer == 0 ? nIn : nOut) + " motor 2 nodes");
  }
  return n;
}

// Row k must be grid node k of the (outer, inner) loops.
void requireNode(const std::vector<const TableRow*>& rows, std::size_t k, int outer,
                 const GridNodes& n, const TableRowNames& name) {
  const int inner = 1 - outer;
  const std::size_t nIn = n.inner.size();
  double want[2];
  want[outer] = n.outer[k / nIn];
  want[inner] = n.inner[k % nIn];
  if (k >= rows.size()) {
    throw std::invalid_argument(name(rows.back()->line) + ": missing grid node " +
                                pairDeg(want[0], want[1]) + " after this row (" +
                                std::to_string(rows.size()) + " of " +
                                std::to_string(n.outer.size() * nIn) + " nodes present)");
  }
  const TableRow& r = *rows[k];
  if (r.v[outer] != want[outer] || r.v[inner] != want[inner]) {
    throw std::invalid_argument(
        name(r.line) + ": missing grid node " + pairDeg(want[0], want[1]) + " before this row " +
        pairDeg(r.v[0], r.v[1]) + " (every " + (outer == 0 ? "motor 1" : "motor 2") +
        " angle needs a row for each of the " + std::to_string(nIn) + " " +
        (outer == 0 ? "motor 2" : "motor 1") + " nodes)");
  }
}

TableGridDeg gridFromRows(const std::vector<TableRow>& all, const TableRowNames& name,
                          std::vector<std::string>& warnings) {
  for (const TableRow& r : all) {
    checkAngle(r.v[kRoleTip], name(r.line) + ": tip");
    checkAngle(r.v[kRoleTilt], name(r.line) + ": tilt");
  }
  const std::vector<const TableRow*> rows = dropRepeats(all, name, warnings);
  if (rows.size() < 4) {
    throw std::invalid_argument(name(rows.back()->line) +
                                ": the table needs at least 2 x 2 grid nodes, got " +
                                std::to_string(rows.size()) + " rows");
  }
  const int outer = outerColumn(rows, name);
  requireSorted(rows, outer, name);
  const GridNodes n = gridNodes(rows, outer, name);
  const std::size_t nOut = n.outer.size(), nIn = n.inner.size();
  TableGridDeg g;
  g.names = name;
  g.n1 = outer == 0 ? n.outer : n.inner;
  g.n2 = outer == 0 ? n.inner : n.outer;
  g.tip.resize(static_cast<Eigen::Index>(g.n1.size()), static_cast<Eigen::Index>(g.n2.size()));
  g.tilt.resizeLike(g.tip);
  g.lines.resize(g.n1.size() * g.n2.size());
  for (std::size_t k = 0; k < nOut * nIn; ++k) {
    requireNode(rows, k, outer, n, name);
    const TableRow& r = *rows[k];
    const Eigen::Index a = static_cast<Eigen::Index>(outer == 0 ? k / nIn : k % nIn);
    const Eigen::Index b = static_cast<Eigen::Index>(outer == 0 ? k % nIn : k / nIn);
    g.tip(a, b) = r.v[kRoleTip];
    g.tilt(a, b) = r.v[kRoleTilt];
    g.lines[static_cast<std::size_t>(a * static_cast<Eigen::Index>(g.n2.size()) + b)] = r.line;
  }
  return g;
}

void checkNodes(const char* name, const std::vector<double>& n) {
  if (n.size() < 2) {
    throw std::invalid_argument(std::string(name) + " needs at least 2 nodes, got " +
                                std::to_string(n.size()));
  }
  for (std::size_t k = 0; k < n.size(); ++k) {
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

// ---- plausibility -------------------------------------------------------------------------------

// |a - b| on the circle [deg].
double angleStep(double a, double b) { return std::abs(std::remainder(a - b, 360.0)); }

// One warning for the neighbouring tip/tilt differences beyond kJumpWarnFactor x the median
// difference along the same motor (and kJumpWarnFloor_deg): the largest, and how many.
void warnAboutJumps(const TableGridDeg& g, std::vector<std::string>& warnings) {
  const auto n1 = static_cast<Eigen::Index>(g.n1.size());
  const auto n2 = static_cast<Eigen::Index>(g.n2.size());
  struct Jump {
    double size{0.0}, bound{0.0}, median{0.0};
    Eigen::Index a{0}, b{0}, a1{0}, b1{0};
    const char* what{""};
    int motor{0};
  };
  Jump worst;
  std::size_t count = 0;
  for (int motor = 1; motor <= 2; ++motor) {
    const Eigen::Index da = motor == 1 ? 1 : 0, db = motor == 1 ? 0 : 1;
    for (const auto& [what, m] :
         {std::pair<const char*, const Eigen::MatrixXd*>{"tip", &g.tip},
          std::pair<const char*, const Eigen::MatrixXd*>{"tilt", &g.tilt}}) {
      std::vector<double> steps;
      steps.reserve(static_cast<std::size_t>(n1 * n2));
      for (Eigen::Index a = 0; a + da < n1; ++a) {
        for (Eigen::Index b = 0; b + db < n2; ++b)
          steps.push_back(angleStep((*m)(a + da, b + db), (*m)(a, b)));
      }
      std::vector<double> sorted = steps;
      const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
      std::nth_element(sorted.begin(), mid, sorted.end());
      const double median = *mid;
      const double bound = std::max(kJumpWarnFloor_deg, kJumpWarnFactor * median);
      std::size_t k = 0;
      for (Eigen::Index a = 0; a + da < n1; ++a) {
        for (Eigen::Index b = 0; b + db < n2; ++b, ++k) {
          if (!(steps[k] > bound)) continue;
          ++count;
          if (steps[k] / bound > worst.size / std::max(worst.bound, 1e-300) || count == 1) {
            worst = Jump{steps[k], bound, median, a, b, a + da, b + db, what, motor};
          }
        }
      }
    }
  }
  if (count == 0) return;
  std::string msg =
      g.where(worst.a, worst.b) + " and " + g.where(worst.a1, worst.b1) + ": " + worst.what +
      " jumps by " + formatDouble(worst.size) + " deg between the neighbouring nodes " +
      pairDeg(g.n1[static_cast<std::size_t>(worst.a)], g.n2[static_cast<std::size_t>(worst.b)]) +
      " and " +
      pairDeg(g.n1[static_cast<std::size_t>(worst.a1)], g.n2[static_cast<std::size_t>(worst.b1)]) +
      ", more than " + formatDouble(kJumpWarnFactor) + " x the table's median " + worst.what +
      " step along motor " + std::to_string(worst.motor) + " (" + formatDouble(worst.median) +
      " deg) and more than " + formatDouble(kJumpWarnFloor_deg) + " deg: a typo?";
  if (count > 1) {
    msg += " (" + std::to_string(count) + " such jumps in the table; the largest relative to its " +
           "bound is shown)";
  }
  warnings.push_back(msg);
}

}  // namespace

// ---- LookupTable --------------------------------------------------------------------------------

LookupTable LookupTable::fromFile(const std::string& path, const LookupTableOptions& options) {
  validateOptions(options);
  return fromCsvText(readTableFile(path), path, options);
}

LookupTable LookupTable::fromCsvText(const std::string& text, const std::string& sourceName,
                                     const LookupTableOptions& options) {
  validateOptions(options);
  LookupTable t;
  t.options_ = options;
  t.source_ = sourceName;
  const TableRowNames names{sourceName, true};
  const std::vector<TableRow> rows =
      readTableCsv(text, sourceName, {options.motor1, options.motor2, options.tip, options.tilt});
  t.build(gridFromRows(rows, names, t.warnings_));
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
  const TableRowNames names{"rows", false};
  std::vector<TableRow> rows(static_cast<std::size_t>(rows_deg.rows()));
  for (Eigen::Index k = 0; k < rows_deg.rows(); ++k) {
    TableRow& r = rows[static_cast<std::size_t>(k)];
    r.line = k;
    for (int c = 0; c < 4; ++c) {
      r.v[c] = rows_deg(k, c);
      if (!std::isfinite(r.v[c])) {
        throw std::invalid_argument(names(k) + ": column " + std::to_string(c) + " (" +
                                    tableRoleName(c) + ") is " + formatDouble(r.v[c]) +
                                    "; values must be finite numbers");
      }
    }
  }
  LookupTable t;
  t.options_ = options;
  t.source_ = "rows";
  t.build(gridFromRows(rows, names, t.warnings_));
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
        const double v = (*m)(a, b);
        if (std::abs(v) <= kTableAngleLimit_deg) continue;  // finite and in range
        const std::string where =
            std::string(name) + "[" + std::to_string(a) + ", " + std::to_string(b) + "]";
        if (!std::isfinite(v)) {
          throw std::invalid_argument(where + " must be finite, got " + formatDouble(v));
        }
        checkAngle(v, where);
      }
    }
  }
  LookupTable t;
  t.options_ = options;
  t.source_ = "grid";
  TableGridDeg g;
  g.n1 = motor1_deg;
  g.n2 = motor2_deg;
  g.tip = tip_deg;
  g.tilt = tilt_deg;
  t.build(g);
  return t;
}

namespace {

// The angle [rad] of the rotation [c1][c0]^T, from its trace and skew part (accurate at any
// angle in [0, pi]).
double relativeAngle(const Mat3& c1, const Mat3& c0) {
  const Mat3 R = c1 * c0.transpose();
  const double s = 0.5 * Vec3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)).norm();
  return std::atan2(s, 0.5 * (R.trace() - 1.0));
}

}  // namespace

void LookupTable::build(const TableGridDeg& g) {
  const auto n1 = static_cast<Eigen::Index>(g.n1.size());
  const auto n2 = static_cast<Eigen::Index>(g.n2.size());
  nodes1_.resize(g.n1.size());
  nodes2_.resize(g.n2.size());
  for (std::size_t k = 0; k < g.n1.size(); ++k) nodes1_[k] = g.n1[k] * kDegToRad;
  for (std::size_t k = 0; k < g.n2.size(); ++k) nodes2_[k] = g.n2[k] * kDegToRad;
  tip_ = g.tip * kDegToRad;
  tilt_ = g.tilt * kDegToRad;
  dcm_.resize(static_cast<std::size_t>(n1 * n2));
  for (Eigen::Index a = 0; a < n1; ++a) {
    for (Eigen::Index b = 0; b < n2; ++b) {
      dcm_[static_cast<std::size_t>(a * n2 + b)] =
          euler2ToDcm(options_.eulerI, options_.eulerJ, tip_(a, b), tilt_(a, b));
    }
  }
  // Neighbouring attitudes must be well within pi of each other for slerp's short geodesic.
  const double maxRot = kMaxNeighbourRotation_deg * kDegToRad;
  maxRateGain_ = 0.0;
  for (Eigen::Index a = 0; a < n1; ++a) {
    for (Eigen::Index b = 0; b < n2; ++b) {
      for (const auto& [da, db] : {std::pair<int, int>{1, 0}, std::pair<int, int>{0, 1}}) {
        if (a + da >= n1 || b + db >= n2) continue;
        const Mat3& c0 = dcm_[static_cast<std::size_t>(a * n2 + b)];
        const Mat3& c1 = dcm_[static_cast<std::size_t>((a + da) * n2 + b + db)];
        const double rot = relativeAngle(c1, c0);
        const double dTheta =
            da ? nodes1_[static_cast<std::size_t>(a + 1)] - nodes1_[static_cast<std::size_t>(a)]
               : nodes2_[static_cast<std::size_t>(b + 1)] - nodes2_[static_cast<std::size_t>(b)];
        maxRateGain_ = std::max(maxRateGain_, rot / dTheta);
        if (rot > maxRot) {
          throw std::invalid_argument(
              g.where(a, b) + " and " + g.where(a + da, b + db) + ": nodes " +
              pairDeg(g.n1[static_cast<std::size_t>(a)], g.n2[static_cast<std::size_t>(b)]) +
              " and " +
              pairDeg(g.n1[static_cast<std::size_t>(a + da)],
                      g.n2[static_cast<std::size_t>(b + db)]) +
              " differ by a rotation of " + formatDouble(rot / kDegToRad) +
              " deg; neighbouring nodes may differ by at most " +
              formatDouble(kMaxNeighbourRotation_deg) + " deg for the interpolation to be defined");
        }
      }
    }
  }
  warnAboutJumps(g, warnings_);
}

namespace {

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
          formatDouble(lo / kDegToRad) + ", " + formatDouble(hi / kDegToRad) + "] deg (" +
          escapeForMessage(source_, 4096) + "); the table clamps only when built with clamp");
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
  if (spline_) {
    const SplineCell s = spline_->cell(a, b);
    const Vec2 v = splineCellAngles(s, s.n1lo + u1 * s.w1, s.n2lo + u2 * s.w2);
    return euler2ToDcm(options_.eulerI, options_.eulerJ, v(0), v(1));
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
    if (spline_) return spline_->nodeAngles(static_cast<int>(na), static_cast<int>(nb));
    return Vec2(tip_(na, nb), tilt_(na, nb));
  }
  return cellTipTilt(a, b, u1, u2);
}

Vec2 LookupTable::cellTipTilt(int a, int b, double u1, double u2) const {
  if (!spline_) return dcmToEuler2(options_.eulerI, options_.eulerJ, cellDcm(a, b, u1, u2));
  const int n1 = static_cast<int>(nodes1_.size()), n2 = static_cast<int>(nodes2_.size());
  if (a < 0 || a >= n1 - 1 || b < 0 || b >= n2 - 1) {
    throw std::invalid_argument("cellTipTilt: cell (" + std::to_string(a) + ", " +
                                std::to_string(b) + ") is outside [0, " + std::to_string(n1 - 2) +
                                "] x [0, " + std::to_string(n2 - 2) + "]");
  }
  const SplineCell s = spline_->cell(a, b);
  const Vec2 v = splineCellAngles(s, s.n1lo + u1 * s.w1, s.n2lo + u2 * s.w2);
  return Vec2(wrapAnglePi(v(0)), wrapAnglePi(v(1)));
}

LookupTable LookupTable::withInterpolation(TableInterpolation interpolation,
                                           double sigma_rad) const {
  if (interpolation != TableInterpolation::kSlerp && interpolation != TableInterpolation::kCubic) {
    throw std::invalid_argument("interpolation must be kSlerp (0) or kCubic (1), got " +
                                std::to_string(static_cast<int>(interpolation)));
  }
  if (interpolation == TableInterpolation::kSlerp && sigma_rad != 0.0) {
    throw std::invalid_argument(
        "sigma_rad = " + formatDouble(sigma_rad) +
        " applies only to the cubic interpolation (kCubic, a smoothing spline); the slerp "
        "interpolates the node attitudes exactly: expected sigma_rad = 0 with kSlerp");
  }
  LookupTable t = *this;
  if (spline_ && !spline_->warning().empty()) {  // this table's own spline: not the new one's
    t.warnings_.erase(std::remove(t.warnings_.begin(), t.warnings_.end(), spline_->warning()),
                      t.warnings_.end());
  }
  t.spline_.reset();
  if (interpolation == TableInterpolation::kCubic) {
    t.spline_ = std::make_shared<const TableSpline>(nodes1_, nodes2_, tip_, tilt_, sigma_rad,
                                                    escapeForMessage(source_, 4096));
    if (!t.spline_->warning().empty()) t.warnings_.push_back(t.spline_->warning());
  }
  const auto n1 = static_cast<Eigen::Index>(nodes1_.size());
  const auto n2 = static_cast<Eigen::Index>(nodes2_.size());
  for (Eigen::Index a = 0; a < n1; ++a) {
    for (Eigen::Index b = 0; b < n2; ++b) {
      const Vec2 v = t.spline_ ? t.spline_->nodeAngles(static_cast<int>(a), static_cast<int>(b))
                               : Vec2(tip_(a, b), tilt_(a, b));
      t.dcm_[static_cast<std::size_t>(a * n2 + b)] =
          euler2ToDcm(options_.eulerI, options_.eulerJ, v(0), v(1));
    }
  }
  t.maxRateGain_ = t.nodeRateGain();
  if (t.spline_) t.maxRateGain_ = std::max(t.maxRateGain_, t.splineRateGain());
  return t;
}

double LookupTable::nodeRateGain() const {
  const auto n1 = static_cast<Eigen::Index>(nodes1_.size());
  const auto n2 = static_cast<Eigen::Index>(nodes2_.size());
  double gain = 0.0;
  for (Eigen::Index a = 0; a < n1; ++a) {
    for (Eigen::Index b = 0; b < n2; ++b) {
      const Mat3& c0 = dcm_[static_cast<std::size_t>(a * n2 + b)];
      if (a + 1 < n1) {
        const Mat3& c1 = dcm_[static_cast<std::size_t>((a + 1) * n2 + b)];
        gain = std::max(gain, relativeAngle(c1, c0) /
                                  (nodes1_[static_cast<std::size_t>(a + 1)] -
                                   nodes1_[static_cast<std::size_t>(a)]));
      }
      if (b + 1 < n2) {
        const Mat3& c1 = dcm_[static_cast<std::size_t>(a * n2 + b + 1)];
        gain = std::max(gain, relativeAngle(c1, c0) /
                                  (nodes2_[static_cast<std::size_t>(b + 1)] -
                                   nodes2_[static_cast<std::size_t>(b)]));
      }
    }
  }
  return gain;
}

double LookupTable::splineRateGain() const {
  double gain = 0.0;
  const int c1 = static_cast<int>(nodes1_.size()) - 1, c2 = static_cast<int>(nodes2_.size()) - 1;
  for (int a = 0; a < c1; ++a) {
    for (int b = 0; b < c2; ++b) {
      const SplineCell s = spline_->cell(a, b);
      for (double u1 : {0.0, 0.5, 1.0}) {
        for (double u2 : {0.0, 0.5, 1.0}) {
          Jet2 tip, tilt;
          splineCellAngleJets(s, s.n1lo + u1 * s.w1, s.n2lo + u2 * s.w2, tip, tilt);
          // |J_k| = |d tilt/d theta_k e_j + d tip/d theta_k C_j(tilt) e_i|, orthogonal terms.
          for (int k = 0; k < 2; ++k) gain = std::max(gain, std::hypot(tip.d[k], tilt.d[k]));
        }
      }
    }
  }
  return gain;
}

bool LookupTable::contains(double theta1, double theta2) const {
  return std::isfinite(theta1) && std::isfinite(theta2) &&
         theta1 >= nodes1_.front() - kTableEdgeTol && theta1 <= nodes1_.back() + kTableEdgeTol &&
         theta2 >= nodes2_.front() - kTableEdgeTol && theta2 <= nodes2_.back() + kTableEdgeTol;
}

Eigen::MatrixX2d LookupTable::reachableBoundary() const {
  if (spline_) return spline_->boundary();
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

}  // namespace gimbalkit
