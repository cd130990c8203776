// The 1D chute start-up reference (chute_startup_reference.h): finite volumes
// in z, SUNDIALS ARKStep in t.
#include <granular/core/errors.h>
#include <granular/continuum/chute_startup_reference.h>

#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <cmath>
#include <exception>
#include <sstream>
#include <utility>

namespace granular::continuum
{
  using continuum::ChuteGeometry;
  using rheology::ViscosityLaw;
  using rheology::ViscosityOutput;

  namespace
  {
    /// The semi-discrete operator du/dt = f(u) on the unknowns u_1..u_N.
    struct Operator
    {
      const ViscosityLaw *law = nullptr;
      unsigned int        N   = 0;
      double dz = 0, mass = 0, drive = 0; // φρ_p and g sinθ
      std::vector<double> face_pressure;  // P at z_{j+1/2}, j = 0..N−1
      std::vector<double> tau, slope;     // face stress and dτ/dγ̇ (scratch)
      std::exception_ptr  error;          // exceptions must not cross the C library

      double node(const double *u, unsigned int j) const { return j == 0 ? 0.0 : u[j - 1]; }

      /// Face stresses τ_j = η(|γ̇_j|, P_j) γ̇_j and their slopes η + |γ̇| ∂η/∂|γ̇|.
      void face_stresses(const double *u)
      {
        for (unsigned int j = 0; j < N; ++j)
          {
            const double          rate = (node(u, j + 1) - node(u, j)) / dz;
            const ViscosityOutput out  = law->evaluate({std::abs(rate), face_pressure[j]});
            tau[j]   = out.eta * rate;
            slope[j] = out.eta + std::abs(rate) * out.d_eta_d_shear_rate;
          }
      }

      void rhs(const double *u, double *f)
      {
        face_stresses(u);
        for (unsigned int i = 1; i < N; ++i)
          f[i - 1] = (tau[i] - tau[i - 1]) / (mass * dz) + drive;
        // Top node: half cell with a stress-free surface.
        f[N - 1] = -2.0 * tau[N - 1] / (mass * dz) + drive;
      }

      void jacobian(const double *u, SUNMatrix J)
      {
        face_stresses(u);
        const double c = 1.0 / (mass * dz * dz);
        for (unsigned int i = 1; i < N; ++i)
          {
            const long k = i - 1;
            SM_ELEMENT_B(J, k, k) = -(slope[i] + slope[i - 1]) * c;
            SM_ELEMENT_B(J, k, k + 1) = slope[i] * c;
            if (k > 0)
              SM_ELEMENT_B(J, k, k - 1) = slope[i - 1] * c;
          }
        const long k = N - 1;
        SM_ELEMENT_B(J, k, k) = -2.0 * slope[N - 1] * c;
        if (k > 0)
          SM_ELEMENT_B(J, k, k - 1) = 2.0 * slope[N - 1] * c;
      }
    };

    int rhs_callback(realtype, N_Vector y, N_Vector f, void *data)
    {
      auto *op = static_cast<Operator *>(data);
      try
        {
          op->rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(f));
          return 0;
        }
      catch (...)
        {
          op->error = std::current_exception();
          return -1;
        }
    }

    int jacobian_callback(realtype, N_Vector y, N_Vector, SUNMatrix J, void *data, N_Vector, N_Vector, N_Vector)
    {
      auto *op = static_cast<Operator *>(data);
      try
        {
          SUNMatZero(J);
          op->jacobian(N_VGetArrayPointer(y), J);
          return 0;
        }
      catch (...)
        {
          op->error = std::current_exception();
          return -1;
        }
    }
  } // namespace

  struct ChuteStartup1D::Integrator
  {
    Operator        op;
    SUNContext      context = nullptr;
    N_Vector        y       = nullptr;
    SUNMatrix       A       = nullptr;
    SUNLinearSolver solver  = nullptr;
    void           *memory  = nullptr;
    double          t       = 0.0;

    ~Integrator()
    {
      ARKStepFree(&memory);
      SUNLinSolFree(solver);
      SUNMatDestroy(A);
      N_VDestroy(y);
      SUNContext_Free(&context);
    }

    void check(int flag, const char *call) const
    {
      if (flag >= 0)
        return;
      std::ostringstream m;
      m << "chute start-up 1D: " << call << " failed with ARKode flag " << flag << " at t = " << t << " s";
      throw NumericalFailure(m.str());
    }
  };

  ChuteStartup1D::ChuteStartup1D(const ViscosityLaw &law_, const ChuteStartupOptions &settings_)
    : ChuteStartup1D(law_, settings_, std::vector<double>(settings_.n_cells + 1, 0.0))
  {}

  ChuteStartup1D::ChuteStartup1D(const ViscosityLaw         &law_,
                                 const ChuteStartupOptions &settings_,
                                 const std::vector<double>  &initial_velocity)
    : law(law_)
    , settings(settings_)
  {
    const ChuteGeometry &g = settings.geometry;
    // BagnoldProfile would throw NumericalFailure for steep slopes, which a
    // transient may legitimately explore, so validate by hand here.
    if (!(g.depth > 0.0) || !(g.angle > 0.0 && g.angle < M_PI / 2) ||
        !(g.solid_fraction > 0.0 && g.solid_fraction < 1.0) || !(g.gravity > 0.0) ||
        !(settings.grain_density > 0.0))
      throw InputError("chute start-up 1D: need depth > 0 m, angle in (0, pi/2), solid fraction in (0, 1), "
                       "gravity > 0 and grain density > 0");
    if (settings.n_cells < 2 || settings.n_cells > 100000)
      throw InputError("chute start-up 1D: number of cells must lie in [2, 100000], got " +
                       std::to_string(settings.n_cells));
    if (initial_velocity.size() != settings.n_cells + 1)
      throw InputError("chute start-up 1D: initial velocity needs n_cells + 1 = " +
                       std::to_string(settings.n_cells + 1) + " values");
    const double dz = g.depth / settings.n_cells;
    for (unsigned int i = 0; i <= settings.n_cells; ++i)
      z.push_back(i * dz);
    start(initial_velocity);
  }

  ChuteStartup1D::~ChuteStartup1D() = default;

  void ChuteStartup1D::start(const std::vector<double> &u0)
  {
    const ChuteGeometry &g = settings.geometry;
    integrator             = std::make_unique<Integrator>();
    Integrator &it         = *integrator;
    Operator   &op         = it.op;
    op.law                 = &law;
    op.N                   = settings.n_cells;
    op.dz                  = g.depth / op.N;
    op.mass                = g.solid_fraction * settings.grain_density;
    op.drive               = g.gravity * std::sin(g.angle);
    op.tau.assign(op.N, 0.0);
    op.slope.assign(op.N, 0.0);
    for (unsigned int j = 0; j < op.N; ++j)
      op.face_pressure.push_back(op.mass * g.gravity * std::cos(g.angle) * (g.depth - (j + 0.5) * op.dz));

    if (SUNContext_Create(nullptr, &it.context) != 0)
      throw NumericalFailure("chute start-up 1D: SUNContext_Create failed");
    it.y = N_VNew_Serial(op.N, it.context);
    for (unsigned int i = 1; i <= op.N; ++i)
      NV_Ith_S(it.y, i - 1) = u0[i];
    it.memory = ARKStepCreate(nullptr, rhs_callback, 0.0, it.y, it.context);
    if (it.memory == nullptr)
      throw NumericalFailure("chute start-up 1D: ARKStepCreate failed");
    it.check(ARKStepSetUserData(it.memory, &op), "ARKStepSetUserData");
    it.check(ARKStepSStolerances(it.memory, settings.relative_tolerance, settings.absolute_tolerance),
             "ARKStepSStolerances");
    it.A      = SUNBandMatrix(op.N, 1, 1, it.context);
    it.solver = SUNLinSol_Band(it.y, it.A, it.context);
    it.check(ARKStepSetLinearSolver(it.memory, it.solver, it.A), "ARKStepSetLinearSolver");
    it.check(ARKStepSetJacFn(it.memory, jacobian_callback), "ARKStepSetJacFn");
    it.check(ARKStepSetMaxNumSteps(it.memory, settings.max_steps), "ARKStepSetMaxNumSteps");
    // The creeping (near-static) regime has η/η_flow ~ 1e5 and hλ up to ~1e6.
    // ARKode computes its embedded error estimate from f at the stages, so
    // an unconverged Newton correction δ enters it as hλδ: with the default
    // Newton tolerance (0.1 of the error tolerance) steps are rejected until
    // ARK_ERR_FAILURE. Hence a Newton tolerance of 1e-6 (≈ 1/(hλ)) with up to
    // 10 iterations and a fresh Jacobian every step (it is tridiagonal, so
    // cheap), and the stiffly accurate, L-stable ARK4(3)7L[2]SA table
    // (Kennedy & Carpenter 2019). With these the creep test passes up to
    // N = 640; the default table (SDIRK 5-3-4) and looser Newton settings
    // failed it (measured, see docs/theory/rheology.md §4).
    it.check(ARKStepSetTableNum(it.memory, ARKODE_ARK437L2SA_DIRK_7_3_4, ARKODE_ERK_NONE), "ARKStepSetTableNum");
    it.check(ARKStepSetLSetupFrequency(it.memory, 1), "ARKStepSetLSetupFrequency");
    it.check(ARKStepSetNonlinConvCoef(it.memory, 1e-6), "ARKStepSetNonlinConvCoef");
    it.check(ARKStepSetMaxNonlinIters(it.memory, 10), "ARKStepSetMaxNonlinIters");
    // Failures are reported through NumericalFailure with diagnostics.
    it.check(ARKStepSetErrFile(it.memory, nullptr), "ARKStepSetErrFile");
  }

  void ChuteStartup1D::advance_to(double t)
  {
    Integrator &it = *integrator;
    if (!(t >= it.t))
      throw InputError("chute start-up 1D: cannot integrate backwards to t = " + std::to_string(t));
    if (t == it.t)
      return;
    double     reached = it.t;
    const int  flag    = ARKStepEvolve(it.memory, t, it.y, &reached, ARK_NORMAL);
    it.t               = reached;
    if (it.op.error)
      std::rethrow_exception(std::exchange(it.op.error, nullptr));
    if (flag < 0)
      {
        const ChuteStartupStatistics st = statistics();
        double                       h_last = 0.0;
        ARKStepGetLastStep(it.memory, &h_last);
        std::ostringstream m;
        m << "chute start-up 1D: ARKStepEvolve failed with ARKode flag " << flag << " ("
          << ARKStepGetReturnFlagName(flag) << ") at t = " << it.t << " s on the way to " << t
          << " s; steps = " << st.steps << ", error-test failures = " << st.failed_steps
          << ", Newton iterations = " << st.newton_iterations << ", last step = " << h_last
          << " s, surface velocity = " << NV_Ith_S(it.y, it.op.N - 1) << " m/s";
        throw NumericalFailure(m.str());
      }
  }

  double ChuteStartup1D::time() const
  {
    return integrator->t;
  }

  std::vector<double> ChuteStartup1D::velocity() const
  {
    std::vector<double> u(z.size(), 0.0);
    for (unsigned int i = 1; i < z.size(); ++i)
      u[i] = NV_Ith_S(integrator->y, i - 1);
    return u;
  }

  ChuteStartupStatistics ChuteStartup1D::statistics() const
  {
    ChuteStartupStatistics s;
    void *mem = integrator->memory;
    ARKStepGetNumSteps(mem, &s.steps);
    ARKStepGetNumErrTestFails(mem, &s.failed_steps);
    ARKStepGetNumNonlinSolvIters(mem, &s.newton_iterations);
    ARKStepGetNumJacEvals(mem, &s.jacobian_evaluations);
    return s;
  }
} // namespace granular::continuum
