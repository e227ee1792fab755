#include "dynamics/system.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dynamics/pantograph_block.hpp"
#include "dynamics/pantograph_preload.hpp"
#include "fem/beam_element.hpp"
#include "linkage/four_bar.hpp"
#include "model/validation.hpp"

namespace catenaria::dynamics {

using Triplets = std::vector<Eigen::Triplet<double>>;

namespace {

void appendShifted(const SparseMatrix& a, int offset, double scale, Triplets& t) {
    t.reserve(t.size() + static_cast<std::size_t>(a.nonZeros()));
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
    // A dropper slack in the static state (as-built statics): K holds its linear bar and the
    // law its offset k·(geometric − unstretched) < 0, so at u = 0 the bar would push with
    // k·slack; the load k·slack·b cancels that, and the dropper carries nothing until taut.
    for (std::size_t i = 0, first = 0; i < st.catenaries.size(); ++i) {
        const auto& dds = st.catenaries[i].design.droppers;
        for (std::size_t d = 0; d < dds.size(); ++d)
            if (dds[d].slack > 0.0)
                m_droppers[first + d].b.addTo(m_f, dds[d].stiffness * dds[d].slack);
        first += dds.size();
    }
    for (std::size_t p = 0; p < c.train.size(); ++p) {
        m_preloads.push_back(pantographPreload(c, st, static_cast<int>(p)));
        const PantographBlock b =
            buildPantographBlock(c.train[p].type, c.operation.speed, m_preloads.back().force);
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

Vector System::contactStiffnessBound() const {
    // Penalty contact, a spring k between the head (m_h) and the wire under it (m_w, worst at a
    // node): its mode has ω² = k (1/m_h + 1/m_w). Each side gets the whole of it, so that the
    // head's part and the catenary's part, taken apart, each bound the coupled value: the head
    // k (1 + m_h / min m_w), a contact-wire node k (1 + m_w / min m_h).
    double kc = 0.0;
    for (std::size_t p = 0; p < m_case->train.size(); ++p)
        for (std::size_t j = 0; j < m_case->train[p].type.contactElements.size(); ++j) {
            const ScalarLaw l = contactLaw(static_cast<int>(p), static_cast<int>(j));
            if (l.kind == LawKind::Penalty)
                kc = std::max(kc, l.stiffness);
        }
    Vector kDiag = Vector::Zero(m_size);
    if (kc == 0.0)
        return kDiag;
    std::vector<int> wireDofs;
    for (int cat = 0; cat < static_cast<int>(m_statics->catenaries.size()); ++cat) {
        const auto& mesh = *m_statics->catenaries[cat].mesh;
        for (int node = 0; node < mesh.nodeCount(); ++node) {
            const int d = mesh.dof(node, fem::Wire::Contact, false);
            if (d >= 0)
                wireDofs.push_back(m_catOffset[cat] + d);
        }
    }
    const bool lumped = m_lumped.size() == m_size;
    double minWire = std::numeric_limits<double>::infinity();
    double minHead = std::numeric_limits<double>::infinity();
    if (lumped) {
        for (int d : wireDofs)
            minWire = std::min(minWire, m_lumped[d]);
        for (const auto& pd : m_pantos)
            minHead = std::min(minHead, m_lumped[pd.first]);
    }
    for (const auto& pd : m_pantos)
        kDiag[pd.first] +=
            lumped && std::isfinite(minWire) ? kc * (1.0 + m_lumped[pd.first] / minWire) : kc;
    for (int d : wireDofs)
        kDiag[d] += lumped && std::isfinite(minHead) ? kc * (1.0 + m_lumped[d] / minHead) : kc;
    return kDiag;
}

double System::rayleighAlpha() const {
    double a = 0.0;
    for (const auto& cat : m_case->catenaries)
        a = std::max(a, cat.rayleighAlpha);
    return a;
}

double System::rayleighBeta() const {
    double b = 0.0;
    for (const auto& cat : m_case->catenaries)
        b = std::max(b, cat.rayleighBeta);
    return b;
}

std::string System::describeDof(int dof) const {
    char buf[160];
    for (std::size_t p = 0; p < m_pantos.size(); ++p) {
        const auto& pd = m_pantos[p];
        if (dof < pd.first || dof >= pd.first + pd.count)
            continue;
        const int i = dof - pd.first;
        const double m = m_case->train[p].type.masses[i];
        if (i == 0)
            std::snprintf(buf, sizeof buf, "pantograph %zu's head (%.4g kg)", p + 1, m);
        else
            std::snprintf(buf, sizeof buf, "pantograph %zu's mass %d of %d (%.4g kg)", p + 1, i + 1,
                          pd.count, m);
        return buf;
    }
    for (int cat = static_cast<int>(m_catOffset.size()) - 1; cat >= 0; --cat) {
        if (dof < m_catOffset[cat])
            continue;
        const auto& mesh = *m_statics->catenaries[cat].mesh;
        const int full = mesh.freeToFull()[dof - m_catOffset[cat]];
        const int nodes = mesh.nodeCount();
        const int node = full < 4 * nodes ? full / 4 : (full - 4 * nodes) / 2;
        const char* wire = full >= 4 * nodes     ? "stitch wire"
                           : (full % 4) / 2 == 0 ? "contact wire"
                                                 : "messenger wire";
        double shortest = std::numeric_limits<double>::infinity();
        if (node > 0)
            shortest = mesh.x(node) - mesh.x(node - 1);
        if (node + 1 < nodes)
            shortest = std::min(shortest, mesh.x(node + 1) - mesh.x(node));
        std::string where;
        for (const auto& d : mesh.droppers())
            if (d.node == node)
                where = d.stitchSupport >= 0
                            ? ", at stitch dropper " + std::to_string(d.index + 1) +
                                  " of support " + std::to_string(d.stitchSupport + 1)
                            : ", at dropper " + std::to_string(d.index + 1) + " of span " +
                                  std::to_string(d.span + 1);
        std::snprintf(buf, sizeof buf,
                      "the %s of catenary \"%s\" at x = %.2f m (elements of %.3g m", wire,
                      m_case->catenaries[cat].name.c_str(), mesh.x(node), shortest);
        return buf + where + ")";
    }
    return SecondOrderSystem::describeDof(dof);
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
