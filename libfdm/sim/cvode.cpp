#include "libfdm/sim/cvode.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>

#include "libfdm/sim/dynamics.h"

namespace sortie {

namespace {

constexpr int kSize = 14;  // quaternion 4, inertial rates 3, ECI position 3 and velocity 3, epa

// CVODE integrates the change over the frame, y = x - x0: its error test then weighs that
// change, not the 2e7 ft of the ECI position, so the local error stays near atol instead of
// rtol * |r| (which accumulates over thousands of frames).
struct Target {
  const Model* m = nullptr;
  State* s = nullptr;
  double x0[kSize] = {};
};

void to_state(const double* y, EomState& x) {
  for (int i = 0; i < 4; ++i) x.q_i2b[i] = y[i];
  for (int i = 0; i < 3; ++i) {
    x.w_bi[i] = y[4 + i];
    x.r_eci[i] = y[7 + i];
    x.v_eci[i] = y[10 + i];
  }
  x.epa = y[13];
}

void from_state(const EomState& x, double* y) {
  for (int i = 0; i < 4; ++i) y[i] = x.q_i2b[i];
  for (int i = 0; i < 3; ++i) {
    y[4 + i] = x.w_bi[i];
    y[7 + i] = x.r_eci[i];
    y[10 + i] = x.v_eci[i];
  }
  y[13] = x.epa;
}

int rhs(double /*t*/, N_Vector y, N_Vector ydot, void* user) {
  auto* tg = static_cast<Target*>(user);
  State& s = *tg->s;
  double x[kSize];
  const double* dy = N_VGetArrayPointer(y);
  for (int i = 0; i < kSize; ++i) x[i] = tg->x0[i] + dy[i];
  to_state(x, s.x);
  evaluate(*tg->m, s, Discrete::kHold);
  double* d = N_VGetArrayPointer(ydot);
  const EomDerivative& xd = s.xdot;
  for (int i = 0; i < 4; ++i) d[i] = xd.q_dot[i];
  for (int i = 0; i < 3; ++i) {
    d[4 + i] = xd.w_dot[i];
    d[7 + i] = xd.r_dot[i];
    d[10 + i] = xd.v_dot[i];
  }
  d[13] = tg->m->planet.rotation_rad_s;
  for (int i = 0; i < kSize; ++i)
    if (!std::isfinite(d[i])) return 1;  // recoverable: CVODE retries with a smaller step
  return 0;
}

}  // namespace

struct CvodeScratch::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNNonlinearSolver nls = nullptr;
  void* mem = nullptr;
  Target target;
  double rtol = -1.0, atol = -1.0;

  Impl() {
    SUNContext_Create(nullptr, &ctx);
    y = N_VNew_Serial(kSize, ctx);
    N_VConst(0.0, y);
    mem = CVodeCreate(CV_ADAMS, ctx);
    CVodeInit(mem, rhs, 0.0, y);
    nls = SUNNonlinSol_FixedPoint(y, 0, ctx);
    CVodeSetNonlinearSolver(mem, nls);
    CVodeSetUserData(mem, &target);
    CVodeSetMaxNumSteps(mem, 100000);
  }
  ~Impl() {
    CVodeFree(&mem);
    SUNNonlinSolFree(nls);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
};

CvodeScratch::CvodeScratch() = default;
CvodeScratch::~CvodeScratch() = default;
CvodeScratch::CvodeScratch(const CvodeScratch&) {}
CvodeScratch& CvodeScratch::operator=(const CvodeScratch&) {
  impl_.reset();
  return *this;
}
CvodeScratch::CvodeScratch(CvodeScratch&&) noexcept = default;
CvodeScratch& CvodeScratch::operator=(CvodeScratch&&) noexcept = default;

bool integrate_cvode(const Model& m, State& s, std::string& error) {
  if (!s.cvode.impl_) s.cvode.impl_ = std::make_unique<CvodeScratch::Impl>();
  CvodeScratch::Impl& w = *s.cvode.impl_;
  w.target.m = &m;
  w.target.s = &s;
  const double rtol = s.v[m.s.cvode_rtol], atol = s.v[m.s.cvode_atol];
  if (!(rtol > 0.0) || !(atol > 0.0)) {
    error = "simulation/integrator/cvode/rtol and atol must be positive";
    return false;
  }
  from_state(s.x, w.target.x0);
  N_VConst(0.0, w.y);
  CVodeReInit(w.mem, 0.0, w.y);
  if (rtol != w.rtol || atol != w.atol) {
    CVodeSStolerances(w.mem, rtol, atol);
    w.rtol = rtol;
    w.atol = atol;
  }
  const EomDerivative start = s.xdot;
  double t = 0.0;
  const int flag = CVode(w.mem, s.dt, w.y, &t, CV_NORMAL);
  if (flag < 0) {
    error = std::string("CVODE failed: ") + CVodeGetReturnFlagName(flag);
    return false;
  }
  double x[kSize];
  const double* dy = N_VGetArrayPointer(w.y);
  for (int i = 0; i < kSize; ++i) x[i] = w.target.x0[i] + dy[i];
  to_state(x, s.x);
  s.x.q_i2b.normalize();
  s.xdot = start;  // the frame's derivative is recomputed by evaluate() after integration
  return true;
}

}  // namespace sortie
