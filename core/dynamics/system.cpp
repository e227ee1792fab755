#include "dynamics/system.hpp"

#include <cmath>

#include "dynamics/pantograph_block.hpp"
#include "fem/beam_element.hpp"
#include "linkage/four_bar.hpp"
#include "model/validation.hpp"

namespace catenaria::dynamics {

using Triplets = std::vector<Eigen::Triplet<double>>;

namespace {

void appendShifted(const SparseMatrix& a, int offset, double scale, Triplets& t) {
    for (int c = 0; c < a.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(a, c); it; ++it)
            t.emplace_back(it.row() + offset, c + offset, scale * it.value());
}

}  // namespace

System::System(const SimulationCase& c, const statics::LineStatics& st, MassMatrix massKind)
    : m_case(&c), m_statics(&st) {
    const bool lumped = massKind == MassMatrix::Lumped;
    int offset = 0;
    for (const auto& cs : st.catenaries) {
        m_catOffset.push_back(offset);
        offset += cs.mesh->dofCount();
    }
    for (const auto& tp : c.train) {
        m_pantos.push_back({offset, static_cast<int>(tp.type.masses.size())});
        offset += static_cast<int>(tp.type.masses.size());
    }
    m_size = offset;

    Triplets kt, mt, ct;
    m_lumped = lumped ? Vector::Zero(m_size) : Vector();
    for (std::size_t i = 0; i < st.catenaries.size(); ++i) {
        const auto& cs = st.catenaries[i];
        const auto& cat = c.catenaries[i];
        const int o = m_catOffset[i];
        appendShifted(cs.matrices.stiffness, o, 1.0, kt);
        appendShifted(cs.matrices.stiffness, o, cat.rayleighBeta, ct);
        if (lumped) {
            for (int d = 0; d < cs.matrices.lumpedMass.size(); ++d) {
                mt.emplace_back(o + d, o + d, cs.matrices.lumpedMass[d]);
                ct.emplace_back(o + d, o + d, cat.rayleighAlpha * cs.matrices.lumpedMass[d]);
                m_lumped[o + d] = cs.matrices.lumpedMass[d];
            }
        } else {
            appendShifted(cs.matrices.mass, o, 1.0, mt);
            appendShifted(cs.matrices.mass, o, cat.rayleighAlpha, ct);
        }
        // Droppers: tension-only corrections on top of the linear bar in K.
        const auto drops =
            statics::dropperElements(*cs.mesh, cs.design, o, static_cast<int>(m_droppers.size()));
        m_droppers.insert(m_droppers.end(), drops.begin(), drops.end());
    }
    m_f = Vector::Zero(m_size);
    for (std::size_t p = 0; p < c.train.size(); ++p) {
        const PantographBlock b = buildPantographBlock(c.train[p].type, c.operation.speed);
        const int o = m_pantos[p].first;
        for (int i = 0; i < b.mass.size(); ++i) {
            mt.emplace_back(o + i, o + i, b.mass[i]);
            if (lumped)
                m_lumped[o + i] = b.mass[i];
            m_f[o + i] = b.load[i];
            for (int j = 0; j < b.mass.size(); ++j) {
                if (b.stiffness(i, j) != 0.0)
                    kt.emplace_back(o + i, o + j, b.stiffness(i, j));
                if (b.damping(i, j) != 0.0)
                    ct.emplace_back(o + i, o + j, b.damping(i, j));
            }
        }
    }
    m_k.resize(m_size, m_size);
    m_k.setFromTriplets(kt.begin(), kt.end());
    m_m.resize(m_size, m_size);
    m_m.setFromTriplets(mt.begin(), mt.end());
    m_c.resize(m_size, m_size);
    m_c.setFromTriplets(ct.begin(), ct.end());
    m_datum = c.catenaries.front().support(0).contactHeight;
    for (std::size_t p = 0; p < c.train.size(); ++p) {
        const auto& t = c.train[p].type;
        if (!t.linkage)
            continue;
        if (t.masses.size() != 2)
            throw InputError("pantograph " + std::to_string(p + 1) +
                             ": a linkage pantograph has two masses (head and frame).");
        const auto s = linkage::solveFrame(*t.linkage, t.linkageAlpha0);
        if (!s)
            throw InputError("pantograph " + std::to_string(p + 1) +
                             ": its linkage does not close at the working angle.");
        FrameModel f;
        f.pantograph = static_cast<int>(p);
        f.dof = m_pantos[p].first + 1;
        f.yD0 = linkage::inertiaAt(*t.linkage, *s).yD;
        f.alpha = t.linkageAlpha0;
        m_frames.push_back(f);
    }
}

std::vector<int> System::stateForceDofs() const {
    std::vector<int> d;
    for (const auto& f : m_frames)
        d.push_back(f.dof);
    return d;
}

// The frame's nonlinear force minus its linearization (eq. 13 against eq. 14–15), on the frame
// DOF y (y_D = y_D(α0) + y):  f = −[(I − m_D) ÿ + J ẏ² + (g/y_D′ + F − k_D y) + (c_O/y_D′² − c_D)
// ẏ], g = k_O (α − α_k) − M_O, α from y_D(α) = y_D0 + y by Newton's method.
void System::stateForces(const Vector& u, const Vector& v, const Vector& a,
                         std::vector<double>& out) const {
    out.assign(m_frames.size(), 0.0);
    for (std::size_t i = 0; i < m_frames.size(); ++i) {
        const FrameModel& f = m_frames[i];
        const auto& t = m_case->train[f.pantograph].type;
        const linkage::Linkage& l = *t.linkage;
        const double target = f.yD0 + u[f.dof];
        double alpha = f.alpha;
        linkage::Inertia in;
        for (int it = 0; it < 30; ++it) {
            const auto s = linkage::solveFrame(l, alpha);
            if (!s)
                throw RunError("pantograph " + std::to_string(f.pantograph + 1) +
                               ": its frame left the range where the linkage closes.");
            in = linkage::inertiaAt(l, *s);
            const double step = (in.yD - target) / in.dyD;
            alpha -= step;
            if (std::abs(step) < 1e-13)
                break;
        }
        f.alpha = alpha;
        const double y = u[f.dof], yd = v[f.dof], ydd = a[f.dof];
        const double g = l.k_O * (alpha - l.alphaK) - l.M_O;
        const double mD = t.masses[1], kD = t.stiffness[1], cD = t.damping[1], F = t.staticForce;
        out[i] = -((in.I - mD) * ydd + in.J * yd * yd + (g / in.dyD + F - kD * y) +
                   (l.c_O / (in.dyD * in.dyD) - cD) * yd);
    }
}

void System::weights(int cat, double x, double zone, SparseVector& b, double& h) const {
    const auto& cs = m_statics->catenaries[cat];
    const auto& mesh = *cs.mesh;
    const int o = m_catOffset[cat];
    // Contact zone of length l with a uniform weighting f(x) = 1/l (eq. 17), integrated with
    // 8 Gauss–Legendre-like midpoint samples (each evaluated with the beam shape functions, so
    // the force moves smoothly along and across elements); l = 0 is a point contact.
    const int samples = zone > 0.0 ? 8 : 1;
    h = 0.0;
    for (int q = 0; q < samples; ++q) {
        const double xq = zone > 0.0 ? x - 0.5 * zone + zone * (q + 0.5) / samples : x;
        const double wq = 1.0 / samples;
        double local = 0.0;
        const int e = mesh.elementAt(xq, local);
        const fem::Vector4 n = fem::shapeFunctions(local, mesh.elementLength(e));
        const int nodes[4] = {e, e, e + 1, e + 1};
        const bool rot[4] = {false, true, false, true};
        for (int k = 0; k < 4; ++k) {
            h += wq * n[k] *
                 cs.design.staticState[fem::fullIndex(nodes[k], fem::Wire::Contact, rot[k])];
            const int d = mesh.dof(nodes[k], fem::Wire::Contact, rot[k]);
            if (d < 0)
                continue;
            b.index.push_back(o + d);
            b.value.push_back(-wq * n[k]);
        }
    }
}

ScalarLaw System::contactLaw(int p, int j) const {
    const auto& s = m_case->solver;
    const double ke = m_case->train[p].type.contactElements[j].stiffness;
    ScalarLaw l;
    if (s.contact == ContactMethod::Penalty) {
        l.kind = LawKind::Penalty;
        l.stiffness = ke > 0.0 ? 1.0 / (1.0 / s.contactStiffness + 1.0 / ke) : s.contactStiffness;
    } else if (ke > 0.0) {
        l.kind = LawKind::Penalty;  // constraint on the massless element: its spring remains
        l.stiffness = ke;
    } else {
        l.kind = LawKind::Lagrange;
    }
    return l;
}

bool System::rayleighStructure(Vector& alpha, Vector& beta, SparseMatrix& extra) const {
    alpha = Vector::Zero(m_size);
    beta = Vector::Zero(m_size);
    for (std::size_t i = 0; i < m_statics->catenaries.size(); ++i) {
        const int n = m_statics->catenaries[i].mesh->dofCount();
        alpha.segment(m_catOffset[i], n).setConstant(m_case->catenaries[i].rayleighAlpha);
        beta.segment(m_catOffset[i], n).setConstant(m_case->catenaries[i].rayleighBeta);
    }
    // The pantographs' dampers: C restricted to their DOFs.
    std::vector<Eigen::Triplet<double>> t;
    for (int c = 0; c < m_c.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(m_c, c); it; ++it)
            if (c >= m_pantos.front().first)
                t.emplace_back(it.row(), c, it.value());
    extra.resize(m_size, m_size);
    extra.setFromTriplets(t.begin(), t.end());
    return true;
}

bool System::offLineContact(int p, double x, NonlinearElement& out) const {
    double bestDistance = 1e300, height = 0.0;
    for (const auto& cs : m_statics->catenaries) {
        const auto& mesh = *cs.mesh;
        const double a = mesh.x(0), b = mesh.x(mesh.nodeCount() - 1);
        if (x >= a && x <= b)
            return false;
        const int node = x < a ? 0 : mesh.nodeCount() - 1;
        const double d = x < a ? a - x : x - b;
        if (d < bestDistance) {
            bestDistance = d;
            height = cs.design.staticState[fem::fullIndex(node, fem::Wire::Contact, false)];
        }
    }
    out.b.index = {m_pantos[p].first};
    out.b.value = {1.0};
    out.law = contactLaw(p, 0);
    out.law.offset = height - m_datum;
    out.cacheKey = -1;
    return true;
}

bool System::contactElement(int p, int j, double x, NonlinearElement& out) const {
    const int cat = j < static_cast<int>(m_statics->catenaries.size()) ? j : -1;
    if (cat < 0)
        return false;
    const auto& mesh = *m_statics->catenaries[cat].mesh;
    const double zone = m_case->train[p].type.contactZoneLength;
    if (x - 0.5 * zone < mesh.x(0) || x + 0.5 * zone > mesh.x(mesh.nodeCount() - 1))
        return false;
    out.b.index.clear();
    out.b.value.clear();
    out.b.index.push_back(m_pantos[p].first);  // the head
    out.b.value.push_back(1.0);
    double h = 0.0;
    weights(cat, x, zone, out.b, h);
    out.law = contactLaw(p, j);
    out.law.offset = h - m_datum;
    out.cacheKey = -1;
    return true;
}

double System::contactWireHeight(int cat, double x, const Vector& u) const {
    SparseVector b;
    double h = 0.0;
    weights(cat, x, 0.0, b, h);
    return h - (u.size() ? b.dot(u) : 0.0);  // b holds −N
}

int System::contactSupportDof(int cat, int support) const {
    const auto& mesh = *m_statics->catenaries[cat].mesh;
    const int d = mesh.dof(mesh.supportNodes()[support], fem::Wire::Contact, false);
    return d < 0 ? -1 : m_catOffset[cat] + d;
}

}  // namespace catenaria::dynamics
