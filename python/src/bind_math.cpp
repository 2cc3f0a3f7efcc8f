// Python bindings of src/math: numpy arrays in and out; std::invalid_argument -> ValueError.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "math/attitude.h"
#include "math/bang_bang.h"

namespace py = pybind11;

namespace gimbalkit::python {

void bindMath(py::module_& m) {
  m.attr("kPrvSmallAngle") = kPrvSmallAngle;
  m.attr("kDcmOrthoTol") = kDcmOrthoTol;
  m.attr("kSlerpSmallAngle") = kSlerpSmallAngle;
  m.attr("kEuler2Singular") = kEuler2Singular;

  m.def("tilde", &tilde, py::arg("v"), "Cross-product matrix [v~] (tilde(v) @ w = v x w).");
  m.def("c1", &c1, py::arg("angle"), "Single-axis DCM C1(angle) [rad].");
  m.def("c2", &c2, py::arg("angle"), "Single-axis DCM C2(angle) [rad].");
  m.def("c3", &c3, py::arg("angle"), "Single-axis DCM C3(angle) [rad].");
  m.def("singleAxisDcm", &singleAxisDcm, py::arg("axis"), py::arg("angle"),
        "C_axis(angle) for axis in {1, 2, 3}.");
  m.def("euler2ToDcm", &euler2ToDcm, py::arg("i"), py::arg("j"), py::arg("a"), py::arg("b"),
        "[C_j(b)][C_i(a)] for the two-axis (i-j) sequence.");
  m.def("dcmToEuler2", &dcmToEuler2, py::arg("i"), py::arg("j"), py::arg("dcm"),
        "Angles (a, b) of the (i-j) sequence, each in (-pi, pi].");
  m.def("euler3ToDcm", &euler3ToDcm, py::arg("i"), py::arg("j"), py::arg("k"), py::arg("angles"),
        "[C_k(angles[2])][C_j(angles[1])][C_i(angles[0])].");
  m.def("principalRotationToDcm", &principalRotationToDcm, py::arg("axis"), py::arg("phi"),
        "DCM of a rotation by phi [rad] about axis.");
  m.def(
      "normalizedAxis",
      [](const std::string& name, const Vec3& v) { return normalizedAxis(name.c_str(), v); },
      py::arg("name"), py::arg("v"),
      "v / |v|; raises ValueError naming `name` unless v is finite and of nonzero norm.");
  m.def("prvToDcm", &prvToDcm, py::arg("gamma"));
  m.def("dcmToPrv", &dcmToPrv, py::arg("dcm"), "PRV with Phi in [0, pi].");
  m.def("epToDcm", &epToDcm, py::arg("beta"));
  m.def("dcmToEp", &dcmToEp, py::arg("dcm"), "Sheppard's method; beta0 >= 0.");
  m.def("prvToEp", &prvToEp, py::arg("gamma"));
  m.def("epToPrv", &epToPrv, py::arg("beta"));
  m.def("epCompose", &epCompose, py::arg("beta_FB"), py::arg("beta_BN"), "EP of [FB][BN].");
  m.def("epRelative", &epRelative, py::arg("beta_FN"), py::arg("beta_BN"), "EP of [FN][BN]^T.");
  m.def("mrpToDcm", &mrpToDcm, py::arg("sigma"));
  m.def("dcmToMrp", &dcmToMrp, py::arg("dcm"), "Short-set MRP.");
  m.def("epToMrp", &epToMrp, py::arg("beta"));
  m.def("mrpToEp", &mrpToEp, py::arg("sigma"));
  m.def("prvToMrp", &prvToMrp, py::arg("gamma"));
  m.def("mrpToPrv", &mrpToPrv, py::arg("sigma"));
  m.def("mrpShadow", &mrpShadow, py::arg("sigma"));
  m.def("mrpSwitch", &mrpSwitch, py::arg("sigma"), py::arg("threshold") = 1.0);
  m.def("mrpCompose", &mrpCompose, py::arg("sigma_FB"), py::arg("sigma_BN"), "MRP of [FB][BN].");
  m.def("mrpRelative", &mrpRelative, py::arg("sigma_FN"), py::arg("sigma_BN"),
        "MRP of [FN][BN]^T.");
  m.def("bmatMrp", &bmatMrp, py::arg("sigma"), "[B(sigma)] of MRP kinematics.");
  m.def("mrpRate", &mrpRate, py::arg("sigma"), py::arg("omega"), "sigmaDot = B(sigma) omega / 4.");

  py::class_<PrincipalRotation>(m, "PrincipalRotation")
      .def(py::init([](const Vec3& axis, double angle) {
             return PrincipalRotation{normalizedAxis("axis", axis), angle};
           }),
           py::arg("axis"), py::arg("angle"))
      .def_readonly("axis", &PrincipalRotation::axis)
      .def_readonly("angle", &PrincipalRotation::angle)
      .def("__repr__", [](const PrincipalRotation& p) {
        return "PrincipalRotation(axis=[" + std::to_string(p.axis(0)) + ", " +
               std::to_string(p.axis(1)) + ", " + std::to_string(p.axis(2)) +
               "], angle=" + std::to_string(p.angle) + ")";
      });
  m.def("prvAdd", &prvAdd, py::arg("first"), py::arg("second"),
        "Principal rotation of 'first, then second' (paper Eq. 19).");
  m.def("prvSubtract", &prvSubtract, py::arg("final"), py::arg("initial"),
        "Relative principal rotation (paper Eq. 16).");
  m.def("slerp", &slerp, py::arg("dcm0"), py::arg("dcm1"), py::arg("u"),
        "Spherical linear interpolation between two DCMs.");

  // bang_bang.h: the types the profiles and the dynamics exchange.
  py::enum_<Limit>(m, "Limit", "Which one-sided limit to take where an acceleration jumps.")
      .value("kLeft", Limit::kLeft)
      .value("kRight", Limit::kRight);
  py::class_<RotationSegment>(m, "RotationSegment",
                              "Rest-to-rest bang-bang rotation [P(t)M] = R(Phi(t), axis) [P0M].")
      .def(py::init([](double t0, double tf, const Mat3& dcm_P0M, const Vec3& axis_P,
                       double phiRef, int joint, double jointAngle) {
             return RotationSegment{t0, tf, dcm_P0M, axis_P, phiRef, joint, jointAngle};
           }),
           py::arg("t0"), py::arg("tf"), py::arg("dcm_P0M"), py::arg("axis_P"), py::arg("phiRef"),
           py::arg("joint") = 0, py::arg("jointAngle") = 0.0)
      .def_readwrite("t0", &RotationSegment::t0, "[s] start")
      .def_readwrite("tf", &RotationSegment::tf, "[s] end")
      .def_readwrite("dcm_P0M", &RotationSegment::dcm_P0M, "attitude at t0")
      .def_readwrite("axis_P", &RotationSegment::axis_P, "unit rotation axis")
      .def_readwrite("phiRef", &RotationSegment::phiRef, "[rad] angle covered")
      .def_readwrite("joint", &RotationSegment::joint,
                     "[-] joint driving the segment (gimbal motor 1 or 2; 0 none)")
      .def_readwrite("jointAngle", &RotationSegment::jointAngle,
                     "[rad] joint angle covered (nonzero when joint != 0)")
      .def("ts", &RotationSegment::ts, "[s] switch time");
  py::class_<RotationState>(m, "RotationState", "Prescribed rotation of P relative to M.")
      .def(py::init<>())
      .def_readonly("dcm_PM", &RotationState::dcm_PM, "[PM]")
      .def_readonly("sigma_PM", &RotationState::sigma_PM, "short-set MRP of [PM]")
      .def_readonly("omega_PM_P", &RotationState::omega_PM_P, "[rad/s]")
      .def_readonly("omegaPrime_PM_P", &RotationState::omegaPrime_PM_P, "[rad/s^2]");
}

}  // namespace gimbalkit::python
