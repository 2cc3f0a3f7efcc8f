// SWIG interface of gimbalkit_bsk.svIntegratorSplitRK4 (a bsk-sdk extension module; see
// docs/basilisk.md): Basilisk's RK4 split at the effectors' acceleration jumps.
//   integrator = svIntegratorSplitRK4.svIntegratorSplitRK4(scObject)
//   scObject.setIntegrator(integrator)        # the spacecraft takes ownership
%module svIntegratorSplitRK4

%{
#include "split_rk4_bsk.h"
%}

%pythoncode %{
from Basilisk.architecture.swig_common_model import *
%}

%include "std_string.i"
%include "sys_model.i"

%include "architecture/utilities/bskException.swg"
%default_bsk_exception(
    catch (const std::invalid_argument& e) { SWIG_exception(SWIG_ValueError, e.what()); }
    catch (const std::exception& e) { SWIG_exception(SWIG_RuntimeError, e.what()); });

// The class as SWIG sees it: a StateVecIntegrator made from a DynamicObject (the RK base classes
// in between are templates SWIG need not know).
%include "simulation/dynamics/_GeneralModuleFiles/stateVecIntegrator.h"
class DynamicObject;
namespace gkbsk {
class svIntegratorSplitRK4 : public StateVecIntegrator {
 public:
  svIntegratorSplitRK4(DynamicObject* dyn);
  void integrate(double currentTime, double timeStep);
  unsigned long long getSubstepCount() const;
  unsigned long long getSplitStepCount() const;
  unsigned long long getVelocityJumpCount() const;
  void setApplyVelocityJumps(bool apply);
  bool getApplyVelocityJumps() const;
};
}

%pythoncode %{
import sys
protectAllClasses(sys.modules[__name__])
%}
