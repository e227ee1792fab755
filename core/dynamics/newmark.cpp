// Newmark / HHT-α with one factorization of the effective matrix; slack droppers and contact
// are exact through low-rank corrections (active_set.hpp).
//
// HHT-α (α ≤ 0, β = (1−α)²/4, γ = (1−2α)/2):
//   M a₁ + (1+α)(C v₁ + K u₁ + F_nl,1) − α(C v₀ + K u₀ + F_nl,0) = f,
//   a₁ = c0 (u₁ − u₀) − c1 v₀ − c2 a₀,  v₁ = c3 (u₁ − u₀) − c4 v₀ − c5 a₀,
// so K_eff u₁ = f + M p + (1+α) C q + α (C v₀ + K u₀ + F_nl,0) − (1+α) F_nl,1 with
//   K_eff = c0 M + (1+α)(c3 C + K), p = c0 u₀ + c1 v₀ + c2 a₀, q = c3 u₀ + c4 v₀ + c5 a₀.
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>

#include "dynamics/step_kernels.hpp"
#include "dynamics/time_integrator.hpp"
#include "linalg/sparse_factor.hpp"
#include "model/validation.hpp"

namespace catenaria::dynamics {
namespace {

std::atomic<bool> g_timedFactorChoice{true};

class Newmark final : public TimeIntegrator {
  public:
    explicit Newmark(double alpha) : m_alpha(alpha) {}

    void init(const SecondOrderSystem& sys, double dt, State& s,
              const ContactProvider& contacts) override {
        m_sys = &sys;
        m_dt = dt;
        m_beta = 0.25 * (1.0 - m_alpha) * (1.0 - m_alpha);
        m_gamma = 0.5 - m_alpha;
        c0 = 1.0 / (m_beta * dt * dt);
        c1 = 1.0 / (m_beta * dt);
        c2 = 0.5 / m_beta - 1.0;
        c3 = m_gamma / (m_beta * dt);
        c4 = m_gamma / m_beta - 1.0;
        c5 = dt * (0.5 * m_gamma / m_beta - 1.0);
        const double w = 1.0 + m_alpha;
        SparseMatrix keff = c0 * sys.mass() + w * (c3 * sys.damping() + sys.stiffness());
        keff.makeCompressed();
        chooseFactor(keff);
        // One-product right-hand side for Rayleigh blocks (α_HHT = 0): on a block
        // K_eff = a·M + b·K with a = c0 + c3·α, b = 1 + c3·β, so β·K q = (β/b)(K_eff q − a M q) and
        //   u_lin = K_eff⁻¹ (f + M p̃ + C_extra q) + (β/b)∘q,  p̃ = p + (α − (β/b)·a)∘q.
        m_fast = m_alpha == 0.0 && sys.rayleighStructure(m_ra, m_rb, m_cExtra);
        if (m_fast) {
            m_massDiagonals = SymmetricDiagonals(sys.mass());
            m_extra = SparseEntries(m_cExtra);
            m_gb = m_rb.array() / (1.0 + c3 * m_rb.array());
            // C_extra on a Rayleigh row (a moving window's dashpot, moving_window.hpp): there
            // β K q is taken from K_eff q, which holds c3 C_extra q too, so the row keeps
            // (1 − c3 g) of it. Rows with β = 0 (the pantographs') are multiplied by 1.
            for (std::size_t k = 0; k < m_extra.value.size(); ++k)
                m_extra.value[k] *= 1.0 - c3 * m_gb[m_extra.row[k]];
            m_pq = m_ra.array() - m_gb.array() * (c0 + c3 * m_ra.array());
            m_pqRuns = Runs(m_pq);  // used when it has few runs (one per Rayleigh block)
        }
        // Influence columns by local substitutions where K_eff's columns decay (active_set.hpp).
        m_solver.reset([this](Vector& v) { m_factor.solveInPlace(v); }, keff, w);
        m_elements = sys.droppers();
        m_nDroppers = static_cast<int>(m_elements.size());
        contacts(s.t, m_contacts);
        m_elements.insert(m_elements.end(), m_contacts.begin(), m_contacts.end());
        m_fnl = Vector::Zero(sys.size());
        m_rhs.resize(sys.size());
        m_stateDofs = sys.stateForceDofs();
        m_z.clear();
        for (int d : m_stateDofs) {
            Vector z = Vector::Zero(sys.size());
            z[d] = 1.0;
            m_factor.solveInPlace(z);
            m_z.push_back(std::move(z));
        }
        if (!m_stateDofs.empty())
            sys.stateForces(s.u, s.v, s.a, m_fs);
        m_fsPrev = m_fs;
    }

    void step(State& s, const ContactProvider& contacts, std::vector<double>& forces) override {
        const SecondOrderSystem& sys = *m_sys;
        PhaseClock clock(m_profile);
        if (m_fast) {
            const double c[6] = {c0, c1, c2, c3, c4, c5};
            if (m_pqRuns.value.size() <= 64)
                newmarkPredictors(c, s.u, s.v, s.a, m_pqRuns, m_p, m_q);
            else
                newmarkPredictors(c, s.u, s.v, s.a, m_pq, m_p, m_q);
            m_massDiagonals.multiplyAdd(sys.load(), m_p, m_rhs);
            m_extra.multiplyAdd(m_q, m_rhs);
            clock.mark(Phase::Product);
            // u_lin = K_eff⁻¹ r + (β/b)∘q, the d∘q added as the solve writes back.
            m_factor.solveInPlace(m_rhs, m_gb, m_q);
            clock.mark(Phase::Substitution);
        } else {
            linearPredictor(s, clock);
        }
        finishStep(s, contacts, forces, clock);
    }

    void linearPredictor(const State& s, PhaseClock& clock) {
        const SecondOrderSystem& sys = *m_sys;
        const double w = 1.0 + m_alpha;
        m_p = c0 * s.u + c1 * s.v + c2 * s.a;
        m_q = w * (c3 * s.u + c4 * s.v + c5 * s.a);
        m_rhs = sys.load();
        m_rhs.noalias() += sys.mass() * m_p;
        if (m_alpha != 0.0) {
            m_q.noalias() += m_alpha * s.v;
            m_rhs.noalias() += m_alpha * (sys.stiffness() * s.u + m_fnl);
        }
        m_rhs.noalias() += sys.damping() * m_q;
        clock.mark(Phase::Product);
        m_factor.solveInPlace(m_rhs);  // u_lin
        clock.mark(Phase::Substitution);
    }

    void finishStep(State& s, const ContactProvider& contacts, std::vector<double>& forces,
                    PhaseClock& clock) {
        contacts(s.t + m_dt, m_contacts);
        std::copy(m_contacts.begin(), m_contacts.end(), m_elements.begin() + m_nDroppers);
        clock.mark(Phase::ContactSearch);
        if (m_stateDofs.empty()) {
            m_solver.solve(m_elements, m_rhs, m_active, m_x);
        } else {
            solveWithStateForces(s);
        }
        clock.mark(Phase::ActiveSet);

        // F_nl at t + dt (kept for HHT's α term).
        if (m_alpha != 0.0) {
            m_fnl.setZero();
            for (std::size_t i = 0; i < m_elements.size(); ++i)
                if (m_x[i] != 0.0)
                    m_elements[i].b.addTo(m_fnl, m_x[i]);
        }
        newmarkUpdate(c0, c1, c2, m_dt, m_gamma, m_rhs, s.u, s.v, s.a);
        s.t += m_dt;
        forces.assign(m_x.begin() + m_nDroppers, m_x.end());
        clock.mark(Phase::Update);
    }

    // State-dependent forces (a linkage frame's nonlinear part) at t + dt: a fixed-point
    // iteration on their values, each round the linear solution plus their influence columns
    // and the active set again — no new factorization, no new solve.
    void solveWithStateForces(const State& s) {
        const double w = 1.0 + m_alpha;
        m_base = m_rhs;
        std::vector<double> next;
        for (int it = 0; it < 50; ++it) {
            m_rhs = m_base;
            for (std::size_t i = 0; i < m_stateDofs.size(); ++i)
                m_rhs.noalias() += (w * m_fs[i] - m_alpha * m_fsPrev[i]) * m_z[i];
            m_solver.solve(m_elements, m_rhs, m_active, m_x);
            m_aNew = c0 * (m_rhs - s.u) - c1 * s.v - c2 * s.a;
            m_vNew = s.v + m_dt * ((1.0 - m_gamma) * s.a + m_gamma * m_aNew);
            m_sys->stateForces(m_rhs, m_vNew, m_aNew, next);
            double change = 0.0, size = 1.0;
            for (std::size_t i = 0; i < next.size(); ++i) {
                change = std::max(change, std::abs(next[i] - m_fs[i]));
                size = std::max(size, std::abs(next[i]));
            }
            m_fs = next;
            if (change < 1e-9 * size) {
                m_fsPrev = m_fs;
                return;
            }
        }
        throw RunError(
            "the pantograph frame's nonlinear force did not settle in 50 rounds; reduce the time "
            "step.");
    }

    std::string describe() const override {
        std::ostringstream o;
        o << (m_alpha == 0.0 ? "Newmark average acceleration" : "HHT-alpha");
        if (m_alpha != 0.0)
            o << " (alpha " << m_alpha << ")";
        o << ", " << linalg::backendName(m_factor.backend()) << ", nnz(L) " << m_factor.nnzL();
        return o.str();
    }

    int slackDroppers() const override {
        int n = 0;
        for (int i = 0; i < m_nDroppers && i < static_cast<int>(m_x.size()); ++i)
            n += m_x[i] > 0.0;
        return n;
    }

  private:
    // The factorization that solves fastest on this matrix: the fastest of 15 single solves
    // per backend (the minimum, so that other processes on the machine do not decide it).
    void chooseFactor(const SparseMatrix& keff) {
        using Clock = std::chrono::steady_clock;
        double best = 1e300;
        for (auto b : {linalg::FactorBackend::PartitionedBanded, linalg::FactorBackend::Banded,
                       linalg::FactorBackend::EigenNatural, linalg::FactorBackend::Cholmod}) {
            linalg::SparseFactor f(b);
            if (!f.factorize(keff))
                continue;
            Vector v = Vector::Ones(keff.rows());
            double t = 1e300;
            for (int i = 0; i < 15; ++i) {
                const auto t0 = Clock::now();
                f.solveInPlace(v);
                t = std::min(t, std::chrono::duration<double>(Clock::now() - t0).count());
            }
            if (t < best) {
                best = t;
                m_factor = std::move(f);
            }
            if (!g_timedFactorChoice)
                break;  // reproducible: the first backend that factorizes
        }
        if (best == 1e300)
            throw RunError(
                "the effective matrix of the implicit integrator is not positive "
                "definite.");
    }

    const SecondOrderSystem* m_sys = nullptr;
    double m_alpha, m_beta = 0.25, m_gamma = 0.5, m_dt = 0.0;
    double c0 = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0, c5 = 0;
    linalg::SparseFactor m_factor;
    ActiveSetSolver m_solver;
    std::vector<NonlinearElement> m_elements, m_contacts;
    int m_nDroppers = 0;
    std::vector<char> m_active;
    std::vector<double> m_x;
    Vector m_fnl, m_rhs, m_p, m_q, m_aNew, m_vNew, m_base;
    std::vector<int> m_stateDofs;
    std::vector<Vector> m_z;
    std::vector<double> m_fs, m_fsPrev;
    bool m_fast = false;
    Vector m_ra, m_rb, m_gb, m_pq;
    Runs m_pqRuns;
    SparseMatrix m_cExtra;
    SymmetricDiagonals m_massDiagonals;
    SparseEntries m_extra;
};

}  // namespace

void setTimedFactorChoice(bool timed) {
    g_timedFactorChoice = timed;
}

bool timedFactorChoice() {
    return g_timedFactorChoice;
}

std::unique_ptr<TimeIntegrator> makeNewmark(double hhtAlpha) {
    return std::make_unique<Newmark>(hhtAlpha);
}

Vector staticEquilibrium(const SecondOrderSystem& sys, const ContactProvider& contacts,
                         std::vector<double>* contactForces) {
    linalg::SparseFactor f;
    if (!f.factorize(sys.stiffness()))
        throw RunError("the system's stiffness matrix is not positive definite.");
    // K's columns do not decay: the solver measures that and takes full solves.
    ActiveSetSolver solver([&f](Vector& v) { f.solveInPlace(v); }, sys.stiffness(), 1.0);
    std::vector<NonlinearElement> el = sys.droppers(), cs;
    const std::size_t nd = el.size();
    contacts(0.0, cs);
    el.insert(el.end(), cs.begin(), cs.end());
    Vector u = f.solve(sys.load());
    std::vector<char> active;
    std::vector<double> x;
    solver.solve(el, u, active, x);
    // A linkage frame's nonlinear static force: fixed point on its value.
    const std::vector<int> dofs = sys.stateForceDofs();
    if (!dofs.empty()) {
        const Vector zero = Vector::Zero(sys.size());
        std::vector<double> fs, next;
        sys.stateForces(u, zero, zero, fs);
        for (int it = 0; it < 100; ++it) {
            Vector rhs = sys.load();
            for (std::size_t i = 0; i < dofs.size(); ++i)
                rhs[dofs[i]] += fs[i];
            u = f.solve(rhs);
            solver.solve(el, u, active, x);
            sys.stateForces(u, zero, zero, next);
            double change = 0.0;
            for (std::size_t i = 0; i < next.size(); ++i)
                change = std::max(change, std::abs(next[i] - fs[i]));
            fs = next;
            if (change < 1e-10)
                break;
        }
    }
    if (contactForces)
        contactForces->assign(x.begin() + static_cast<long>(nd), x.end());
    return u;
}

}  // namespace catenaria::dynamics
