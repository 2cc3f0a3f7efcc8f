// Python bindings of the gimbal component: the lookup table and its inverse, the pure gimbal
// profile core, the prescribed-rotation profile helpers and the GimbalProfiler module.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "bind_framework.h"
#include "bindings.h"
#include "math/format.h"
#include "modules/gimbal_profiler.h"
#include "modules/prescribed_profile.h"
#include "profiles/gimbal_motion_plan.h"
#include "profiles/gimbal_profile.h"
#include "profiles/table_kinematics.h"
#include "profiles/lookup_table.h"
#include "profiles/thrust_alignment.h"

namespace py = pybind11;

namespace gimbalkit::python {
namespace {

using TablePtr = std::shared_ptr<LookupTable>;

// Options from Python keyword arguments: columns maps "motor1"/"motor2"/"tip"/"tilt" to a
// header name (str) or a 0-based index (int).
LookupTableOptions makeOptions(const py::object& columns, int eulerI, int eulerJ, bool clamp) {
  LookupTableOptions o;
  o.eulerI = eulerI;
  o.eulerJ = eulerJ;
  o.clamp = clamp;
  if (columns.is_none()) return o;
  if (!py::isinstance<py::dict>(columns)) {
    throw std::invalid_argument(
        "columns must be a dict mapping 'motor1', 'motor2', 'tip', "
        "'tilt' to a column name (str) or index (int)");
  }
  for (const auto& item : columns.cast<py::dict>()) {
    const std::string role = py::str(item.first);
    TableColumn* col = role == "motor1"   ? &o.motor1
                       : role == "motor2" ? &o.motor2
                       : role == "tip"    ? &o.tip
                       : role == "tilt"   ? &o.tilt
                                          : nullptr;
    if (col == nullptr) {
      throw std::invalid_argument("columns: unknown role '" + role +
                                  "'; the roles are 'motor1', 'motor2', 'tip', 'tilt'");
    }
    const py::handle v = item.second;
    if (py::isinstance<py::str>(v)) {
      col->name = v.cast<std::string>();
    } else if (py::isinstance<py::int_>(v) && !py::isinstance<py::bool_>(v)) {
      col->index = v.cast<int>();
      if (col->index < 0) {
        throw std::invalid_argument("columns['" + role + "'] must be a 0-based index >= 0, got " +
                                    std::to_string(col->index));
      }
    } else {
      throw std::invalid_argument("columns['" + role +
                                  "'] must be a column name (str) or a "
                                  "0-based index (int), got " +
                                  std::string(py::str(py::type::of(v).attr("__name__"))));
    }
  }
  return o;
}

// Table with its loading warnings sent to Python's warnings.warn.
TablePtr withWarnings(LookupTable t) {
  auto p = std::make_shared<LookupTable>(std::move(t));
  if (!p->warnings().empty()) {
    const py::object warn = py::module_::import("warnings").attr("warn");
    for (const auto& w : p->warnings())
      warn(w, py::reinterpret_borrow<py::object>(PyExc_UserWarning), 2);
  }
  return p;
}

py::array_t<double> toArray(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

using DArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

void bindTable(py::module_& m) {
  py::class_<StepCountSolution>(m, "StepCountSolution",
                                "Whole step counts for a tip/tilt reference and the residual.")
      .def_readonly("theta1Ref", &StepCountSolution::theta1Ref, "[rad] exact motor 1 angle")
      .def_readonly("theta2Ref", &StepCountSolution::theta2Ref, "[rad] exact motor 2 angle")
      .def_readonly("steps1", &StepCountSolution::steps1, "[steps] motor 1 (Eq. 1, rounded)")
      .def_readonly("steps2", &StepCountSolution::steps2, "[steps] motor 2 (Eq. 1, rounded)")
      .def_readonly("theta1Final", &StepCountSolution::theta1Final, "[rad]")
      .def_readonly("theta2Final", &StepCountSolution::theta2Final, "[rad]")
      .def_readonly("tipReached", &StepCountSolution::tipReached, "[rad]")
      .def_readonly("tiltReached", &StepCountSolution::tiltReached, "[rad]")
      .def_readonly("tipResidual", &StepCountSolution::tipResidual, "[rad] reached - reference")
      .def_readonly("tiltResidual", &StepCountSolution::tiltResidual, "[rad] reached - reference")
      .def_readonly("pointingResidual", &StepCountSolution::pointingResidual,
                    "[rad] principal angle between reached and reference attitudes")
      .def("__repr__", [](const StepCountSolution& s) {
        return "StepCountSolution(steps1=" + std::to_string(s.steps1) +
               ", steps2=" + std::to_string(s.steps2) +
               ", pointingResidual=" + std::to_string(s.pointingResidual) + ")";
      });

  py::enum_<TableInterpolation>(m, "TableInterpolation",
                                "How a LookupTable interpolates between its nodes.")
      .value("kSlerp", TableInterpolation::kSlerp,
             "the paper's two-stage slerp of the node attitudes (the default)")
      .value("kCubic", TableInterpolation::kCubic,
             "C2 bicubic spline of (tip, tilt), the attitude by the table's Euler sequence");

  const char* optsDoc =
      "columns: dict role -> column name (str) or 0-based index (int), roles 'motor1', 'motor2', "
      "'tip', 'tilt'; eulerI, eulerJ: the (i-j) sequence of tip and tilt; clamp: clamp queries "
      "outside the table instead of raising.";
  py::class_<LookupTable, TablePtr>(
      m, "LookupTable",
      "Motor-to-gimbal lookup table (degrees in files and factories, radians in queries), "
      "interpolated by slerp between node attitudes (or a cubic spline: withInterpolation). See "
      "docs/gimbal.md.")
      .def_static(
          "fromFile",
          [](const std::string& path, const py::object& columns, int eulerI, int eulerJ,
             bool clamp) {
            return withWarnings(
                LookupTable::fromFile(path, makeOptions(columns, eulerI, eulerJ, clamp)));
          },
          py::arg("path"), py::kw_only(), py::arg("columns") = py::none(), py::arg("eulerI") = 1,
          py::arg("eulerJ") = 2, py::arg("clamp") = false,
          (std::string("Load a CSV table; repeated rows give a UserWarning. ") + optsDoc).c_str())
      .def_static(
          "fromCsvText",
          [](const std::string& text, const std::string& sourceName, const py::object& columns,
             int eulerI, int eulerJ, bool clamp) {
            return withWarnings(LookupTable::fromCsvText(
                text, sourceName, makeOptions(columns, eulerI, eulerJ, clamp)));
          },
          py::arg("text"), py::arg("sourceName") = "<text>", py::kw_only(),
          py::arg("columns") = py::none(), py::arg("eulerI") = 1, py::arg("eulerJ") = 2,
          py::arg("clamp") = false, "Parse CSV text (sourceName stands for the path in messages).")
      .def_static(
          "fromGrid",
          [](const Eigen::VectorXd& motor1_deg, const Eigen::VectorXd& motor2_deg,
             const Eigen::MatrixXd& tip_deg, const Eigen::MatrixXd& tilt_deg, int eulerI,
             int eulerJ, bool clamp) {
            const std::vector<double> a(motor1_deg.data(), motor1_deg.data() + motor1_deg.size());
            const std::vector<double> b(motor2_deg.data(), motor2_deg.data() + motor2_deg.size());
            return withWarnings(LookupTable::fromGrid(
                a, b, tip_deg, tilt_deg, makeOptions(py::none(), eulerI, eulerJ, clamp)));
          },
          py::arg("motor1_deg"), py::arg("motor2_deg"), py::arg("tip_deg"), py::arg("tilt_deg"),
          py::kw_only(), py::arg("eulerI") = 1, py::arg("eulerJ") = 2, py::arg("clamp") = false,
          "Tensor form [deg]: node arrays (n1,), (n2,) and tip/tilt arrays of shape (n1, n2).")
      .def_static(
          "fromRows",
          [](const Eigen::MatrixXd& rows_deg, int eulerI, int eulerJ, bool clamp) {
            return withWarnings(
                LookupTable::fromRows(rows_deg, makeOptions(py::none(), eulerI, eulerJ, clamp)));
          },
          py::arg("rows_deg"), py::kw_only(), py::arg("eulerI") = 1, py::arg("eulerJ") = 2,
          py::arg("clamp") = false,
          "Long form [deg]: an (N, 4) array of rows motor 1, motor 2, tip, tilt (file rules).")
      .def("dcm", py::overload_cast<double, double>(&LookupTable::dcm, py::const_),
           py::arg("theta1"), py::arg("theta2"), "[FM] at the motor angles [rad].")
      .def("mrp", &LookupTable::mrp, py::arg("theta1"), py::arg("theta2"),
           "Short-set MRP sigma_FM at the motor angles [rad].")
      .def("tipTilt", py::overload_cast<double, double>(&LookupTable::tipTilt, py::const_),
           py::arg("theta1"), py::arg("theta2"), "(tip, tilt) [rad] at the motor angles [rad].")
      .def(
          "tipTiltMany",
          [](const LookupTable& t, const DArray& theta1, const DArray& theta2) {
            if (theta1.size() != theta2.size()) {
              throw std::invalid_argument("theta1 and theta2 must have the same size, got " +
                                          std::to_string(theta1.size()) + " and " +
                                          std::to_string(theta2.size()));
            }
            const py::ssize_t n = theta1.size();
            py::array_t<double> out({n, static_cast<py::ssize_t>(2)});
            auto o = out.mutable_unchecked<2>();
            const double* a = theta1.data();
            const double* b = theta2.data();
            for (py::ssize_t k = 0; k < n; ++k) {
              const Vec2 tt = t.tipTilt(a[k], b[k]);
              o(k, 0) = tt(0);
              o(k, 1) = tt(1);
            }
            return out;
          },
          py::arg("theta1"), py::arg("theta2"),
          "(N, 2) array of (tip, tilt) [rad] at arrays of motor angles [rad].")
      .def("cellDcm", &LookupTable::cellDcm, py::arg("a"), py::arg("b"), py::arg("u1"),
           py::arg("u2"), "[FM] of cell (a, b) at cell coordinates (u1, u2).")
      .def("cellTipTilt", &LookupTable::cellTipTilt, py::arg("a"), py::arg("b"), py::arg("u1"),
           py::arg("u2"), "(tip, tilt) [rad] of cell (a, b) at cell coordinates (u1, u2).")
      .def("nodeDcm", &LookupTable::nodeDcm, py::arg("a"), py::arg("b"))
      .def(
          "withInterpolation",
          [](const LookupTable& t, TableInterpolation interpolation, double sigma_rad) {
            auto p = std::make_shared<LookupTable>(t.withInterpolation(interpolation, sigma_rad));
            if (const TableSpline* s = p->spline(); s != nullptr && !s->warning().empty()) {
              py::module_::import("warnings")
                  .attr("warn")(s->warning(), py::reinterpret_borrow<py::object>(PyExc_UserWarning),
                                2);
            }
            return p;
          },
          py::arg("interpolation"), py::arg("sigma_rad") = 0.0,
          "This table interpolated by `interpolation` (a new table; this one is unchanged). "
          "kCubic with sigma_rad > 0 [rad, the tip/tilt noise of a measured table] smooths: the "
          "residual sum of squares of each angle over the N nodes is N sigma_rad^2 (a UserWarning "
          "when that exceeds the scatter about the smoothest fit, which is then the result). "
          "ValueError for sigma_rad < 0 or not finite, or nonzero with kSlerp.")
      .def_property_readonly("interpolation", &LookupTable::interpolation)
      .def_property_readonly("smoothingSigma", &LookupTable::smoothingSigma,
                             "[rad] the smoothing spline's sigma (0: slerp or interpolating)")
      .def_property_readonly(
          "smoothingResidual",
          [](const LookupTable& t) {
            const TableSpline* s = t.spline();
            return std::array<double, 2>{s ? s->residual(0) : 0.0, s ? s->residual(1) : 0.0};
          },
          "[rad^2] (tip, tilt): each angle's residual sum of squares at the nodes, N sigma^2 "
          "for a smoothing spline")
      .def_property_readonly(
          "smoothingParameter",
          [](const LookupTable& t) {
            const TableSpline* s = t.spline();
            return std::array<double, 2>{s ? s->mu(0) : 0.0, s ? s->mu(1) : 0.0};
          },
          "[-] (tip, tilt): the smoothing parameters mu found for the residual target (0: none)")
      .def("contains", &LookupTable::contains, py::arg("theta1"), py::arg("theta2"))
      .def("reachableBoundary", &LookupTable::reachableBoundary,
           "(M, 2) array [rad]: (tip, tilt) of the outer nodes in order.")
      .def("inReachableSet", &LookupTable::inReachableSet, py::arg("tip"), py::arg("tilt"))
      .def_property_readonly(
          "motor1Nodes", [](const LookupTable& t) { return toArray(t.motor1Nodes()); }, "[rad]")
      .def_property_readonly(
          "motor2Nodes", [](const LookupTable& t) { return toArray(t.motor2Nodes()); }, "[rad]")
      .def_property_readonly(
          "tipGrid", [](const LookupTable& t) { return Eigen::MatrixXd(t.tipGrid()); },
          "[rad] shape (n1, n2)")
      .def_property_readonly(
          "tiltGrid", [](const LookupTable& t) { return Eigen::MatrixXd(t.tiltGrid()); },
          "[rad] shape (n1, n2)")
      .def_property_readonly("eulerI", &LookupTable::eulerI)
      .def_property_readonly("eulerJ", &LookupTable::eulerJ)
      .def_property_readonly("clamps", &LookupTable::clamps)
      .def_property_readonly("source", &LookupTable::source)
      .def_property_readonly("warnings", &LookupTable::warnings)
      .def_property_readonly("maxRateGain", &LookupTable::maxRateGain,
                             "[rad/rad] largest rotation between neighbouring nodes per motor "
                             "angle between them: bounds |omega_PM_P| / |thetaDot|")
      .def("__repr__", [](const LookupTable& t) {
        return "LookupTable(source='" + t.source() +
               "', nodes=" + std::to_string(t.motor1Nodes().size()) + "x" +
               std::to_string(t.motor2Nodes().size()) + ", sequence=(" +
               std::to_string(t.eulerI()) + "-" + std::to_string(t.eulerJ()) + ")" +
               (t.spline() ? std::string(", interpolation=cubic") +
                                 (t.smoothingSigma() > 0.0
                                      ? ", sigma_rad=" + formatDouble(t.smoothingSigma())
                                      : std::string())
                           : std::string()) +
               ")";
      });

  m.def("normalizeColumnName", &normalizeColumnName, py::arg("name"));
  m.def(
      "tableColumnAliases",
      []() {
        py::dict d;
        for (const auto& [role, names] : tableColumnAliases()) d[py::str(role)] = names;
        return d;
      },
      "dict role -> accepted (normalised) header names.");
  m.def("motorAnglesForTipTilt", &motorAnglesForTipTilt, py::arg("table"), py::arg("tipRef_rad"),
        py::arg("tiltRef_rad"), py::arg("theta1_0_rad") = 0.0, py::arg("theta2_0_rad") = 0.0,
        "Motor angles [rad] reaching the reference (nearest the start); ValueError outside the "
        "reachable set.");
  m.def("stepCountsForTipTilt", &stepCountsForTipTilt, py::arg("table"), py::arg("tipRef_rad"),
        py::arg("tiltRef_rad"), py::arg("theta1_0_rad"), py::arg("theta2_0_rad"),
        py::arg("stepAngle_rad"), "Whole step counts (Eq. 1 rounded) and the pointing residual.");
}

void bindThrustAlignment(py::module_& m) {
  py::class_<ThrustAlignment>(m, "ThrustAlignment",
                              "A tip/tilt putting a thrust line through a point.")
      .def_readonly("tip", &ThrustAlignment::tip, "[rad] in (-pi, pi]")
      .def_readonly("tilt", &ThrustAlignment::tilt, "[rad] in (-pi, pi]")
      .def_readonly("lambda_", &ThrustAlignment::lambda,
                    "[m] the point's place on the line, from location_P along direction_P")
      .def("__repr__", [](const ThrustAlignment& a) {
        return "ThrustAlignment(tip=" + formatDouble(a.tip) + ", tilt=" + formatDouble(a.tilt) +
               ", lambda_=" + formatDouble(a.lambda) + ")";
      });
  m.def(
      "thrustThroughPoint",
      [](int i, int j, const Vec3& r, const Vec3& loc, const Vec3& dir, double tipFree) {
        return thrustThroughPoint(i, j, r, ThrustLine{loc, dir}, tipFree);
      },
      py::arg("eulerI"), py::arg("eulerJ"), py::arg("r_CM_M"), py::arg("location_P"),
      py::arg("direction_P"), py::arg("tipFree") = 0.0,
      "Every (tip, tilt) [rad] of the (i-j) sequence putting the thrust line (location_P, "
      "direction_P in P) through r_CM_M (M components, from the pivot): up to four.");
  py::class_<AlignmentSteps>(m, "AlignmentSteps",
                             "The step counts putting a thrust line nearest through a point.")
      .def_readonly("target", &AlignmentSteps::target, "the closed-form tip/tilt chosen")
      .def_readonly("steps", &AlignmentSteps::steps, "its whole step counts")
      .def_readonly("offset", &AlignmentSteps::offset,
                    "[m] the point's distance from the line at the angles reached");
  m.def(
      "thrustAlignmentSteps",
      [](const LookupTable& table, const Vec3& r, const Vec3& loc, const Vec3& dir, double t1,
         double t2, double step) {
        return thrustAlignmentSteps(table, r, ThrustLine{loc, dir}, t1, t2, step);
      },
      py::arg("table"), py::arg("r_CM_M"), py::arg("location_P"), py::arg("direction_P"),
      py::arg("theta1_rad"), py::arg("theta2_rad"), py::arg("stepAngle_rad"),
      "Whole step counts from (theta1, theta2) putting the thrust line nearest through r_CM_M: "
      "the closed-form solution nearest the current attitude that the table reaches.");
  m.def(
      "thrustLineOffset",
      [](int i, int j, double tip, double tilt, const Vec3& r, const Vec3& loc, const Vec3& dir) {
        return thrustLineOffset(i, j, tip, tilt, r, ThrustLine{loc, dir});
      },
      py::arg("eulerI"), py::arg("eulerJ"), py::arg("tip"), py::arg("tilt"), py::arg("r_CM_M"),
      py::arg("location_P"), py::arg("direction_P"),
      "[m] distance from r_CM_M to the thrust line at (tip, tilt).");
}

void bindCore(py::module_& m) {
  py::class_<TipTiltLimits>(m, "TipTiltLimits", "Tip and tilt limits [rad]; +-inf: no limit.")
      .def(py::init([](double tipMin, double tipMax, double tiltMin, double tiltMax) {
             TipTiltLimits l{tipMin, tipMax, tiltMin, tiltMax};
             l.validate();
             return l;
           }),
           py::kw_only(), py::arg("tipMin") = -INFINITY, py::arg("tipMax") = INFINITY,
           py::arg("tiltMin") = -INFINITY, py::arg("tiltMax") = INFINITY)
      .def_readwrite("tipMin", &TipTiltLimits::tipMin, "[rad]")
      .def_readwrite("tipMax", &TipTiltLimits::tipMax, "[rad]")
      .def_readwrite("tiltMin", &TipTiltLimits::tiltMin, "[rad]")
      .def_readwrite("tiltMax", &TipTiltLimits::tiltMax, "[rad]")
      .def("validate", &TipTiltLimits::validate)
      .def("contains", &TipTiltLimits::contains, py::arg("tip"), py::arg("tilt"));

  py::class_<GimbalState>(m, "GimbalState", "Gimbal state at one time.")
      .def_readonly("rotation", &GimbalState::rotation)
      .def_readonly("tip", &GimbalState::tip, "[rad]")
      .def_readonly("tilt", &GimbalState::tilt, "[rad]")
      .def_readonly("tipDot", &GimbalState::tipDot, "[rad/s]")
      .def_readonly("tiltDot", &GimbalState::tiltDot, "[rad/s]")
      .def_readonly("theta1", &GimbalState::theta1, "[rad]")
      .def_readonly("theta2", &GimbalState::theta2, "[rad]")
      .def_readonly("movingMotor", &GimbalState::movingMotor);
  py::class_<GimbalStep>(m, "GimbalStep",
                         "One motor step and its geodesic in the step's local time [s].")
      .def_readonly("motor", &GimbalStep::motor)
      .def_readonly("step", &GimbalStep::step)
      .def_readonly("segment", &GimbalStep::segment);

  m.def(
      "evaluateGimbal",
      [](const LookupTable& table, const StepperMotion& m1, const StepperMotion& m2, uint64_t t,
         Limit limit, bool clamp) { return evaluateGimbal(table, m1, m2, t, limit, clamp); },
      py::arg("table"), py::arg("motion1"), py::arg("motion2"), py::arg("t"),
      py::arg("limit") = Limit::kRight, py::arg("clampToTable") = false,
      "Gimbal state at t [ns] (analytic).");
  m.def(
      "evaluateGimbalMany",
      [](const LookupTable& table, const StepperMotion& m1, const StepperMotion& m2,
         const py::array_t<uint64_t, py::array::c_style | py::array::forcecast>& t) {
        const py::ssize_t n = t.size();
        py::array_t<double> sigma({n, static_cast<py::ssize_t>(3)});
        py::array_t<double> omega({n, static_cast<py::ssize_t>(3)});
        py::array_t<double> omegaPrime({n, static_cast<py::ssize_t>(3)});
        py::array_t<double> angles({n, static_cast<py::ssize_t>(4)});
        py::array_t<double> theta({n, static_cast<py::ssize_t>(2)});
        auto s = sigma.mutable_unchecked<2>();
        auto w = omega.mutable_unchecked<2>();
        auto wp = omegaPrime.mutable_unchecked<2>();
        auto a = angles.mutable_unchecked<2>();
        auto th = theta.mutable_unchecked<2>();
        const uint64_t* tp = t.data();
        for (py::ssize_t k = 0; k < n; ++k) {
          const GimbalState g = evaluateGimbal(table, m1, m2, tp[k]);
          for (int c = 0; c < 3; ++c) {
            s(k, c) = g.rotation.sigma_PM(c);
            w(k, c) = g.rotation.omega_PM_P(c);
            wp(k, c) = g.rotation.omegaPrime_PM_P(c);
          }
          a(k, 0) = g.tip;
          a(k, 1) = g.tilt;
          a(k, 2) = g.tipDot;
          a(k, 3) = g.tiltDot;
          th(k, 0) = g.theta1;
          th(k, 1) = g.theta2;
        }
        py::dict out;
        out["sigma_PM"] = sigma;
        out["omega_PM_P"] = omega;
        out["omegaPrime_PM_P"] = omegaPrime;
        out["tipTilt"] = angles;
        out["theta"] = theta;
        return out;
      },
      py::arg("table"), py::arg("motion1"), py::arg("motion2"), py::arg("t"),
      "evaluateGimbal at an array of times [ns]: dict of numpy arrays sigma_PM (N, 3), omega_PM_P, "
      "omegaPrime_PM_P, tipTilt (N, 4: tip, tilt, tipDot, tiltDot) and theta (N, 2).");
  m.def("stepSegment", &stepSegment, py::arg("table"), py::arg("motor"), py::arg("thetaStart"),
        py::arg("thetaEnd"), py::arg("otherTheta"), py::arg("t0"), py::arg("duration"),
        py::arg("clampToTable") = false);
  m.def(
      "gimbalStepsInWindow",
      [](const LookupTable& table, const StepperMotion& m1, const StepperMotion& m2, uint64_t t0,
         uint64_t t1, bool clamp) { return gimbalStepsInWindow(table, m1, m2, t0, t1, clamp); },
      py::arg("table"), py::arg("motion1"), py::arg("motion2"), py::arg("t0"), py::arg("t1"),
      py::arg("clampToTable") = false);
  m.def("findLimitViolation",
        py::overload_cast<const LookupTable&, const StepperMotion&, const StepperMotion&,
                          const TipTiltLimits&>(&findLimitViolation),
        py::arg("table"), py::arg("motion1"), py::arg("motion2"), py::arg("limits"),
        "Message of the first place the motion leaves the limits or the table, else None.");
  m.def("requireSequential",
        py::overload_cast<const StepperMotion&, const StepperMotion&>(&requireSequential),
        py::arg("motion1"), py::arg("motion2"));
  m.def("gimbalFromMotorStates", &gimbalFromMotorStates, py::arg("table"), py::arg("theta1"),
        py::arg("thetaDot1"), py::arg("thetaDDot1"), py::arg("theta2"), py::arg("thetaDot2"),
        py::arg("thetaDDot2"), py::arg("clampToTable") = false,
        "Gimbal state from the motors' sampled theta [rad], thetaDot [rad/s], thetaDDot "
        "[rad/s^2] (StepperMotorMsgPayload): the table attitude and rates along the moving "
        "motor's cell.");
  m.def("tableRateAxis", &tableRateAxis, py::arg("table"), py::arg("motor"), py::arg("theta1"),
        py::arg("theta2"), py::arg("direction"), py::arg("clampToTable") = false,
        "Rate axis w [rad/rad] (numpy (3,)) of the table attitude along one motor, in the cell "
        "that motion towards direction (+1/-1) enters: omega_PM_P = w thetaDot.");
  m.def("findAngleLimitViolation", &findAngleLimitViolation, py::arg("table"), py::arg("theta1"),
        py::arg("theta2"), py::arg("limits"), py::arg("where") = "",
        "Message if the gimbal at these motor angles leaves the table or the limits, else None.");
  m.def("euler2Rates", &euler2Rates, py::arg("i"), py::arg("j"), py::arg("dcm_FM"),
        py::arg("omega_FM_F"), "(tipDot, tiltDot) of the angles dcmToEuler2 reads.");

  m.def("validatePrescribedProfile", &validatePrescribedProfile, py::arg("profile"),
        py::arg("name") = "prescribed rotation profile");
  m.def("profileSegments", &profileSegments, py::arg("profile"),
        "Segments of a PrescribedRotationProfileMsgPayload (times in s).");
  m.def("makePrescribedProfile", &makePrescribedProfile, py::arg("segments"),
        py::arg("validFrom_ns"), py::arg("validUntil_ns"), py::arg("dcm_PM_start"));
  m.def("evaluatePrescribedProfile", &evaluatePrescribedProfile, py::arg("profile"), py::arg("t_s"),
        py::arg("limit") = Limit::kRight,
        "RotationState of the profile at t_s [s] (at rest between segments).");
  m.def("profileBreakpoints", &profileBreakpoints, py::arg("profile"), py::arg("t0_s"),
        py::arg("t1_s"), "Acceleration-jump instants strictly inside (t0_s, t1_s), sorted.");
}

void bindProfiler(py::module_& m) {
  using Mod = GimbalProfiler;
  auto cls = bindModule<Mod>(m, "GimbalProfiler",
                             "Two-axis lookup-table gimbal driven by two stepper motors, from "
                             "their profiles (kProfile) or their states (kState); see "
                             "docs/gimbal.md.");
  py::enum_<Mod::LimitAction>(cls, "LimitAction")
      .value("kReject", Mod::LimitAction::kReject)
      .value("kFlag", Mod::LimitAction::kFlag);
  py::enum_<Mod::MotorInput>(cls, "MotorInput")
      .value("kProfile", Mod::MotorInput::kProfile)
      .value("kState", Mod::MotorInput::kState);
  py::class_<Mod::Config>(cls, "Config", "Set before Reset; read-only afterwards.")
      .def(py::init<>())
      .def_property(
          "table",
          [](const Mod::Config& c) { return std::const_pointer_cast<LookupTable>(c.table); },
          [](Mod::Config& c, const TablePtr& t) { c.table = t; },
          "LookupTable (shared, not copied; None to clear)")
      .def_readwrite("profileHorizon", &Mod::Config::profileHorizon,
                     "[s] window of prescribedRotationProfileOutMsg (>= the task period)")
      .def_readwrite("limits", &Mod::Config::limits, "TipTiltLimits [rad]")
      .def_readwrite("limitAction", &Mod::Config::limitAction, "kReject (raise) or kFlag (count)")
      .def_readwrite("motorInput", &Mod::Config::motorInput,
                     "kProfile (motor1/2ProfileInMsg, exact) or kState (motor1/2InMsg alone)")
      .def_readwrite("kinematics", &Mod::Config::kinematics,
                     "GimbalKinematics.kStepGeodesic (the paper's, sequential) or kTable (the "
                     "table at the instantaneous angles, exact rates, both motors at once)");
  py::class_<Mod::State>(cls, "State", "Read-only copy of the module's state.")
      .def_readonly("isReset", &Mod::State::isReset)
      .def_readonly("lastUpdateTime", &Mod::State::lastUpdateTime, "[ns]")
      .def_readonly("hasOutput", &Mod::State::hasOutput)
      .def_readonly("limitViolationCount", &Mod::State::limitViolationCount,
                    "commands (kProfile) or excursions (kState) that left the limits (kFlag)")
      .def_readonly("outsideLimits", &Mod::State::outsideLimits,
                    "kState: the last update was outside the limits")
      .def_readonly("lastLimitViolation", &Mod::State::lastLimitViolation)
      .def_readonly("output", &Mod::State::output, "GimbalState written at lastUpdateTime");
  cls.def_readwrite("config", &Mod::config)
      .def_property_readonly("state", &Mod::state, py::return_value_policy::copy);
  bindInMsg(cls, "motor1InMsg", &Mod::motor1InMsg);
  bindInMsg(cls, "motor2InMsg", &Mod::motor2InMsg);
  bindInMsg(cls, "motor1ProfileInMsg", &Mod::motor1ProfileInMsg);
  bindInMsg(cls, "motor2ProfileInMsg", &Mod::motor2ProfileInMsg);
  bindOutMsg(cls, "prescribedRotationOutMsg", &Mod::prescribedRotationOutMsg);
  bindOutMsg(cls, "prescribedTranslationOutMsg", &Mod::prescribedTranslationOutMsg);
  bindOutMsg(cls, "gimbalAnglesOutMsg", &Mod::gimbalAnglesOutMsg);
  bindOutMsg(cls, "prescribedRotationProfileOutMsg", &Mod::prescribedRotationProfileOutMsg);
  bindOutMsg(cls, "gimbalMotionProfileOutMsg", &Mod::gimbalMotionProfileOutMsg);
}

void bindTableKinematics(py::module_& m) {
  py::enum_<GimbalKinematics>(m, "GimbalKinematics", "Kinematic model of the gimbal.")
      .value("kStepGeodesic", GimbalKinematics::kStepGeodesic)
      .value("kTable", GimbalKinematics::kTable);
  py::class_<MotorPairKinematics>(m, "MotorPairKinematics", "Both motors at one instant.")
      .def_property_readonly(
          "theta",
          [](const MotorPairKinematics& k) {
            return std::array<double, 2>{k.theta[0], k.theta[1]};
          },
          "[rad] (motor 1, motor 2)")
      .def_property_readonly(
          "thetaDot",
          [](const MotorPairKinematics& k) {
            return std::array<double, 2>{k.thetaDot[0], k.thetaDot[1]};
          },
          "[rad/s]")
      .def_property_readonly(
          "thetaDDot",
          [](const MotorPairKinematics& k) {
            return std::array<double, 2>{k.thetaDDot[0], k.thetaDDot[1]};
          },
          "[rad/s^2]");
  py::class_<GimbalMotionState>(m, "GimbalMotionState",
                                "Rotation, Jacobian columns and motors at one instant.")
      .def_readonly("rotation", &GimbalMotionState::rotation)
      .def_readonly("J1_P", &GimbalMotionState::J1_P, "[rad/rad] d omega_PM_P / d thetaDot1")
      .def_readonly("J2_P", &GimbalMotionState::J2_P, "[rad/rad] d omega_PM_P / d thetaDot2")
      .def_readonly("motors", &GimbalMotionState::motors);
  m.def(
      "evaluateGimbalMotion",
      [](const TablePtr& table, GimbalKinematics kinematics, const StepperMotion& m1,
         const StepperMotion& m2, uint64_t t, Limit limit, bool clampToTable) {
        return evaluateGimbalMotion(table, kinematics, m1, m2, t, limit, clampToTable);
      },
      py::arg("table"), py::arg("kinematics"), py::arg("m1"), py::arg("m2"), py::arg("t"),
      py::arg("limit") = Limit::kRight, py::arg("clampToTable") = false,
      "Gimbal at t [ns] (integer) in either kinematic model, with the Jacobian columns.");
  py::class_<NodeCrossing>(m, "NodeCrossing", "A table node crossed inside a step.")
      .def_readonly("node", &NodeCrossing::node, "index in the motor's node list")
      .def_readonly("tau", &NodeCrossing::tau, "[s] time since the step's start");
  m.def("stepNodeCrossings", &stepNodeCrossings, py::arg("nodes"), py::arg("thetaStart"),
        py::arg("thetaEnd"), py::arg("duration"),
        "Nodes [rad] crossed strictly inside a step of duration [ns], with their instants.");
  m.def("findTableLimitViolation", &findTableLimitViolation, py::arg("table"), py::arg("m1"),
        py::arg("m2"), py::arg("limits"),
        "Message if the (simultaneous) motion in table kinematics leaves the table or the "
        "limits, else None.");
  m.def("tableFingerprint", &tableFingerprint, py::arg("table"),
        "64-bit fingerprint of a table's nodes and values.");
}

}  // namespace

void bindGimbal(py::module_& m) {
  bindTable(m);
  bindCore(m);
  bindThrustAlignment(m);
  bindTableKinematics(m);
  bindProfiler(m);
}

}  // namespace gimbalkit::python
