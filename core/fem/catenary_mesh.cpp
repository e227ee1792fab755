#include "fem/catenary_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace catenaria::fem {
namespace {

// Appends nodes from a (exclusive) to b (inclusive), no element longer than hmax.
void subdivide(std::vector<double>& x, double a, double b, double hmax) {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / hmax - 1e-9)));
    for (int i = 1; i <= n; ++i)
        x.push_back(i == n ? b : a + (b - a) * i / n);
}

// Whether any dropper of the span carries its own designed height or pre-sag.
bool hasDropperGeometry(const Span& span) {
    for (const auto& d : span.droppers)
        if (d.contactHeight || d.presag)
            return true;
    return false;
}

}  // namespace

double designedDropperHeight(const Catenary& c, std::size_t s, std::size_t d) {
    const Span& span = c.spans.at(s);
    const Dropper& dr = span.droppers.at(d);
    if (dr.contactHeight)
        return *dr.contactHeight;
    const double xi = dr.position / span.length;
    const double h0 = c.support(s).contactHeight, h1 = c.support(s + 1).contactHeight;
    const double line = h0 + (h1 - h0) * xi;
    if (dr.presag)
        return line - *dr.presag;
    return line - 4.0 * span.presag * xi * (1.0 - xi);
}

CatenaryMesh::CatenaryMesh(const Catenary& c, double hmax) : m_catenary(&c) {
    const auto sx = c.supportPositions();
    const bool anchors = c.ends == LineEnd::Anchor;
    // Key points in order: (anchor), supports and droppers, (anchor).
    if (anchors) {
        m_x.push_back(sx.front() - c.anchorDistance);
        subdivide(m_x, m_x.back(), sx.front(), hmax);
    } else {
        m_x.push_back(sx.front());
    }
    m_supportNodes.push_back(static_cast<int>(m_x.size()) - 1);
    // Stitch wires: clamps and stitch droppers are key points of the spans they fall in.
    struct KeyPoint {
        double x;
        int dropper;        // index in the span, or −1
        int stitchSupport;  // support of the stitch wire, or −1
        int stitchDropper;  // index in the stitch wire, or −1 for a clamp
    };
    std::vector<std::pair<int, int>> clampNodes(c.spans.size() + 1, {-1, -1});
    for (std::size_t s = 0; s < c.spans.size(); ++s) {
        const Span& span = c.spans[s];
        std::vector<KeyPoint> keys;
        for (std::size_t d = 0; d < span.droppers.size(); ++d)
            keys.push_back({sx[s] + span.droppers[d].position, static_cast<int>(d), -1, -1});
        for (std::size_t sup : {s, s + 1}) {
            const auto& sw = c.support(sup).stitchWire;
            if (!sw)
                continue;
            const double side = sup == s ? 1.0 : -1.0;  // after the span's start, before its end
            keys.push_back({sx[sup] + side * 0.5 * sw->length, -1, static_cast<int>(sup), -1});
            for (std::size_t d = 0; d < sw->droppers.size(); ++d)
                if (side * sw->droppers[d].position > 0.0)
                    keys.push_back({sx[sup] + sw->droppers[d].position, -1, static_cast<int>(sup),
                                    static_cast<int>(d)});
        }
        std::stable_sort(keys.begin(), keys.end(),
                         [](const KeyPoint& a, const KeyPoint& b) { return a.x < b.x; });
        for (const KeyPoint& k : keys) {
            if (k.x > m_x.back() + 1e-9)
                subdivide(m_x, m_x.back(), k.x, hmax);
            const int node = static_cast<int>(m_x.size()) - 1;
            if (k.stitchSupport >= 0 && k.stitchDropper < 0) {
                auto& cn = clampNodes[static_cast<std::size_t>(k.stitchSupport)];
                (k.x < sx[static_cast<std::size_t>(k.stitchSupport)] ? cn.first : cn.second) = node;
                continue;
            }
            MeshDropper md;
            md.node = node;
            md.span = static_cast<int>(s);
            md.x = k.x;
            if (k.stitchSupport >= 0) {
                const auto& sd =
                    c.support(static_cast<std::size_t>(k.stitchSupport))
                        .stitchWire->droppers[static_cast<std::size_t>(k.stitchDropper)];
                md.index = k.stitchDropper;
                md.stitchSupport = k.stitchSupport;
                md.type = sd.type;
                md.cutLength = sd.cutLength;
                md.designHeight = designContactHeight(k.x);
            } else {
                md.index = k.dropper;
                md.type = span.droppers[static_cast<std::size_t>(k.dropper)].type;
                md.cutLength = span.droppers[static_cast<std::size_t>(k.dropper)].cutLength;
                md.designHeight = designedDropperHeight(c, s, static_cast<std::size_t>(k.dropper));
            }
            m_droppers.push_back(md);
        }
        subdivide(m_x, m_x.back(), sx[s + 1], hmax);
        m_supportNodes.push_back(static_cast<int>(m_x.size()) - 1);
    }
    m_stitchClamp.assign(m_x.size(), 0);
    m_stitchInterior.assign(m_x.size(), 0);
    for (std::size_t sup = 0; sup < clampNodes.size(); ++sup) {
        const auto& sw = c.support(sup).stitchWire;
        if (!sw || clampNodes[sup].first < 0 || clampNodes[sup].second < 0)
            continue;  // validation refuses stitch wires at the line ends or longer than a span
        m_stitchWires.push_back(
            {static_cast<int>(sup), clampNodes[sup].first, clampNodes[sup].second, &*sw});
        m_stitchClamp[clampNodes[sup].first] = m_stitchClamp[clampNodes[sup].second] = 1;
        for (int n = clampNodes[sup].first + 1; n < clampNodes[sup].second; ++n)
            m_stitchInterior[n] = 1;
    }
    if (anchors) {
        subdivide(m_x, m_x.back(), sx.back() + c.anchorDistance, hmax);
        m_fixedNodes = {0, static_cast<int>(m_x.size()) - 1};
    } else {
        m_fixedNodes = {m_supportNodes.front(), m_supportNodes.back()};
    }

    // DOF numbering, node by node (banded).
    m_dofs.assign(6 * m_x.size(), -1);
    std::vector<char> cwFixed(m_x.size(), 0), mwFixed(m_x.size(), 0);
    for (int n : m_fixedNodes)
        cwFixed[n] = mwFixed[n] = 1;
    for (std::size_t i = 0; i < m_supportNodes.size(); ++i)
        if (c.support(i).messengerSupport.fixed)
            mwFixed[m_supportNodes[i]] = 1;
    int next = 0;
    auto number = [&](int full) {
        m_dofs[full] = next++;
        m_freeToFull.push_back(full);
    };
    const int nodes = static_cast<int>(m_x.size());
    for (int n = 0; n < nodes; ++n) {
        if (!cwFixed[n])
            number(4 * n + 0);
        number(4 * n + 1);
        if (!mwFixed[n])
            number(4 * n + 2);
        number(4 * n + 3);
        if (m_stitchInterior[n])
            number(4 * nodes + 2 * n);
        if (m_stitchInterior[n] || m_stitchClamp[n])
            number(4 * nodes + 2 * n + 1);
        if (m_stitchClamp[n])  // the stitch wire's w at a clamp is the messenger's
            m_dofs[4 * nodes + 2 * n] = m_dofs[4 * n + 2];
    }
    m_dofCount = next;
}

double CatenaryMesh::designContactHeight(double x) const {
    const Catenary& c = *m_catenary;
    const auto sx = c.supportPositions();
    if (x <= sx.front()) {
        if (c.ends != LineEnd::Anchor || c.anchorDistance <= 0.0)
            return c.support(0).contactHeight;
        const double t = (sx.front() - x) / c.anchorDistance;
        return c.support(0).contactHeight + t * c.anchorContactRise;
    }
    if (x >= sx.back()) {
        const double h = c.lastSupport.contactHeight;
        if (c.ends != LineEnd::Anchor || c.anchorDistance <= 0.0)
            return h;
        const double t = (x - sx.back()) / c.anchorDistance;
        return h + t * c.anchorContactRise;
    }
    std::size_t s = std::upper_bound(sx.begin(), sx.end(), x) - sx.begin() - 1;
    s = std::min(s, c.spans.size() - 1);
    const Span& span = c.spans[s];
    const double local = x - sx[s];
    const double h0 = c.support(s).contactHeight, h1 = c.support(s + 1).contactHeight;
    if (!hasDropperGeometry(span)) {
        const double xi = local / span.length;
        return h0 + (h1 - h0) * xi - 4.0 * span.presag * xi * (1.0 - xi);
    }
    // Straight lines through (0, h0), the designed dropper points and (length, h1).
    double xa = 0.0, ha = h0;
    for (std::size_t d = 0; d < span.droppers.size(); ++d) {
        const double xb = span.droppers[d].position, hb = designedDropperHeight(c, s, d);
        if (local <= xb)
            return xb > xa ? ha + (hb - ha) * (local - xa) / (xb - xa) : hb;
        xa = xb;
        ha = hb;
    }
    return span.length > xa ? ha + (h1 - ha) * (local - xa) / (span.length - xa) : h1;
}

double CatenaryMesh::messengerSupportHeight(int i) const {
    const Support& s = m_catenary->support(static_cast<std::size_t>(i));
    return s.contactHeight + s.encumbrance;
}

int CatenaryMesh::elementAt(double x, double& local) const {
    auto it = std::upper_bound(m_x.begin(), m_x.end(), x);
    int e = static_cast<int>(it - m_x.begin()) - 1;
    e = std::clamp(e, 0, elementCount() - 1);
    local = std::clamp(x - m_x[e], 0.0, elementLength(e));
    return e;
}

}  // namespace catenaria::fem
