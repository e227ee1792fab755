// Small second-order systems for the integrator tests: a pinned tensioned beam on equal
// Hermite elements, optionally with a massless-ish "head" DOF, and a lone pantograph.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "dynamics/second_order_system.hpp"
#include "fem/beam_element.hpp"

namespace catenaria::test {

class BeamSystem final : public dynamics::SecondOrderSystem {
  public:
    // DOFs: w, θ at every node with w fixed at both ends, then `extraMasses` free point masses.
    BeamSystem(double length, int elements, double rho, double ei, double tension, bool lumped,
               std::vector<double> extraMasses = {})
        : m_n(elements), m_h(length / elements) {
        const int nodes = elements + 1;
        m_free.assign(2 * nodes, -1);
        int next = 0;
        for (int i = 0; i < 2 * nodes; ++i)
            if (i != 0 && i != 2 * elements)
                m_free[i] = next++;
        m_beamDofs = next;
        m_size = next + static_cast<int>(extraMasses.size());
        std::vector<Eigen::Triplet<double>> kt, mt;
        m_lumped = Eigen::VectorXd::Zero(m_size);
        for (int e = 0; e < elements; ++e) {
            const fem::Matrix4 ke =
                fem::bendingStiffness(ei, m_h) + fem::geometricStiffness(tension, m_h);
            const fem::Matrix4 me = fem::consistentMass(rho, m_h);
            const fem::Vector4 ml = fem::lumpedMass(rho, m_h);
            for (int a = 0; a < 4; ++a) {
                const int ia = m_free[2 * e + a];
                if (ia < 0)
                    continue;
                if (lumped) {
                    mt.emplace_back(ia, ia, ml[a]);
                    m_lumped[ia] += ml[a];
                }
                for (int b = 0; b < 4; ++b) {
                    const int ib = m_free[2 * e + b];
                    if (ib < 0)
                        continue;
                    kt.emplace_back(ia, ib, ke(a, b));
                    if (!lumped)
                        mt.emplace_back(ia, ib, me(a, b));
                }
            }
        }
        for (std::size_t k = 0; k < extraMasses.size(); ++k) {
            const int d = m_beamDofs + static_cast<int>(k);
            mt.emplace_back(d, d, extraMasses[k]);
            m_lumped[d] = extraMasses[k];
        }
        m_k.resize(m_size, m_size);
        m_k.setFromTriplets(kt.begin(), kt.end());
        m_m.resize(m_size, m_size);
        m_m.setFromTriplets(mt.begin(), mt.end());
        m_c.resize(m_size, m_size);
        m_f = Eigen::VectorXd::Zero(m_size);
        if (!lumped)
            m_lumped.resize(0);
    }
    int size() const override { return m_size; }
    const dynamics::SparseMatrix& stiffness() const override { return m_k; }
    const dynamics::SparseMatrix& mass() const override { return m_m; }
    const dynamics::SparseMatrix& damping() const override { return m_c; }
    const Eigen::VectorXd& lumpedMass() const override { return m_lumped; }
    const Eigen::VectorXd& load() const override { return m_f; }
    const std::vector<dynamics::NonlinearElement>& droppers() const override { return m_none; }
    Eigen::VectorXd& load() { return m_f; }

    // The weights −N(x) of the wire at x in a contact vector b (DOF, value pairs).
    void addWire(double x, double scale, dynamics::SparseVector& b) const {
        int e = std::min(static_cast<int>(x / m_h), m_n - 1);
        const fem::Vector4 n = fem::shapeFunctions(x - e * m_h, m_h);
        for (int a = 0; a < 4; ++a) {
            const int d = m_free[2 * e + a];
            if (d < 0)
                continue;
            b.index.push_back(d);
            b.value.push_back(scale * n[a]);
        }
    }
    double wireAt(double x, const Eigen::VectorXd& u) const {
        dynamics::SparseVector b;
        addWire(x, 1.0, b);
        return b.dot(u);
    }
    int extraDof(int k) const { return m_beamDofs + k; }

  private:
    int m_n;
    double m_h;
    std::vector<int> m_free;
    int m_beamDofs = 0, m_size = 0;
    dynamics::SparseMatrix m_k, m_m, m_c;
    Eigen::VectorXd m_lumped, m_f;
    std::vector<dynamics::NonlinearElement> m_none;
};

}  // namespace catenaria::test
