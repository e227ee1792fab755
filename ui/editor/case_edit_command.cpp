#include "ui/editor/case_edit_command.hpp"

#include <QJsonDocument>
#include <QJsonObject>

#include "db/case_json.hpp"
#include "ui/editor/case_editor.hpp"

namespace catenaria::ui {
namespace {

// A field of the case reached by `get` (a pointer into the case, null when it has none).
template <class Get>
CaseField field(const QString& key, Get get) {
    return {key, [get](const SimulationCase& from, SimulationCase& to) {
                auto* source = get(const_cast<SimulationCase&>(from));
                auto* target = get(to);
                if (source && target)
                    *target = *source;
            }};
}

// The case with the field `f` taken from `from`, written as its file would be: equal to
// `json` when the field is the same in both.
bool differs(const CaseField& f, const SimulationCase& from, const SimulationCase& to,
             const QJsonObject& json) {
    SimulationCase probe = to;
    f.copy(from, probe);
    return db::caseToJson(probe) != json;
}

// A field with the finer fields it holds (a catenary: its wires, its spans; a span: its
// length, its droppers, …).
struct Node {
    CaseField f;
    std::function<std::vector<Node>()> children;
};

// Appends the field of `node` when it differs between the cases, replaced by the finer fields
// that differ when they account for the whole change.
void collect(const Node& node, const SimulationCase& before, const SimulationCase& after,
             const QJsonObject& afterJson, std::vector<CaseField>& out) {
    if (!differs(node.f, before, after, afterJson))
        return;
    if (node.children) {
        std::vector<CaseField> parts;
        for (const Node& child : node.children())
            collect(child, before, after, afterJson, parts);
        if (!parts.empty()) {
            // A member the finer list misses would otherwise be left out of the undo.
            SimulationCase probe = after, whole = after;
            for (const CaseField& p : parts)
                p.copy(before, probe);
            node.f.copy(before, whole);
            if (db::caseToJson(probe) == db::caseToJson(whole)) {
                out.insert(out.end(), parts.begin(), parts.end());
                return;
            }
        }
    }
    out.push_back(node.f);
}

template <class T>
T* at(std::vector<T>& v, std::size_t i) {
    return i < v.size() ? &v[i] : nullptr;
}

Catenary* catenaryOf(SimulationCase& c, std::size_t k) {
    return at(c.catenaries, k);
}

Span* spanOf(SimulationCase& c, std::size_t k, std::size_t i) {
    Catenary* cat = catenaryOf(c, k);
    return cat ? at(cat->spans, i) : nullptr;
}

std::vector<Node> spanNodes(std::size_t k, std::size_t i) {
    const QString p = QString("catenary %1, span %2.").arg(k + 1).arg(i + 1);
    auto member = [&](const QString& name, auto ptr) {
        return Node{field(p + name,
                          [k, i, ptr](SimulationCase& c) {
                              Span* s = spanOf(c, k, i);
                              return s ? &(s->*ptr) : nullptr;
                          }),
                    {}};
    };
    return {member("length", &Span::length), member("start", &Span::start),
            member("presag", &Span::presag), member("droppers", &Span::droppers)};
}

Node catenaryNode(const SimulationCase& before, const SimulationCase& after, std::size_t k) {
    const QString p = QString("catenary %1").arg(k + 1);
    const bool sameSpans = before.catenaries[k].spans.size() == after.catenaries[k].spans.size();
    const std::size_t spans = before.catenaries[k].spans.size();
    return {field(p, [k](SimulationCase& c) { return catenaryOf(c, k); }),
            [p, k, sameSpans, spans] {
                auto member = [&](const QString& name, auto ptr) {
                    return Node{field(p + "." + name,
                                      [k, ptr](SimulationCase& c) {
                                          Catenary* x = catenaryOf(c, k);
                                          return x ? &(x->*ptr) : nullptr;
                                      }),
                                {}};
                };
                std::vector<Node> out = {
                    member("name", &Catenary::name),
                    member("contact wire", &Catenary::contactWire),
                    member("messenger wire", &Catenary::messengerWire),
                    member("rayleigh alpha", &Catenary::rayleighAlpha),
                    member("rayleigh beta", &Catenary::rayleighBeta),
                    member("start", &Catenary::startX),
                    member("last support", &Catenary::lastSupport),
                    member("ends", &Catenary::ends),
                    member("anchor distance", &Catenary::anchorDistance),
                    member("anchor contact rise", &Catenary::anchorContactRise),
                    member("anchor messenger rise", &Catenary::anchorMessengerRise)};
                Node all = member("spans", &Catenary::spans);
                if (sameSpans)
                    all.children = [p, k, spans] {
                        std::vector<Node> perSpan;
                        for (std::size_t i = 0; i < spans; ++i)
                            perSpan.push_back(
                                {field(QString("%1, span %2").arg(p).arg(i + 1),
                                       [k, i](SimulationCase& c) { return spanOf(c, k, i); }),
                                 [k, i] { return spanNodes(k, i); }});
                        return perSpan;
                    };
                out.push_back(all);
                return out;
            }};
}

}  // namespace

std::vector<CaseField> changedFields(const SimulationCase& before, const SimulationCase& after) {
    const QJsonObject afterJson = db::caseToJson(after);
    std::vector<CaseField> out;
    auto top = [&](const CaseField& f, std::function<std::vector<Node>()> children = {}) {
        collect(Node{f, std::move(children)}, before, after, afterJson, out);
    };
    top(field("name", [](SimulationCase& c) { return &c.name; }));
    top(field("description", [](SimulationCase& c) { return &c.description; }));
    top(field("provenance", [](SimulationCase& c) { return &c.provenance; }));
    // The line.
    CaseField catenaries = field("catenaries", [](SimulationCase& c) { return &c.catenaries; });
    if (before.catenaries.size() == after.catenaries.size()) {
        for (std::size_t k = 0; k < before.catenaries.size(); ++k)
            collect(catenaryNode(before, after, k), before, after, afterJson, out);
    } else {
        top(catenaries);
    }
    // The train.
    CaseField train = field("train", [](SimulationCase& c) { return &c.train; });
    if (before.train.size() == after.train.size()) {
        const std::size_t n = before.train.size();
        top(train, [n] {
            std::vector<Node> parts;
            for (std::size_t i = 0; i < n; ++i) {
                const QString p = QString("pantograph %1.").arg(i + 1);
                parts.push_back({field(p + "type",
                                       [i](SimulationCase& c) -> PantographType* {
                                           auto* t = at(c.train, i);
                                           return t ? &t->type : nullptr;
                                       }),
                                 {}});
                parts.push_back({field(p + "offset",
                                       [i](SimulationCase& c) -> double* {
                                           auto* t = at(c.train, i);
                                           return t ? &t->offset : nullptr;
                                       }),
                                 {}});
            }
            return parts;
        });
    } else {
        top(train);
    }
    // Operation, solver, evaluation: member by member.
    top(field("operation.speed", [](SimulationCase& c) { return &c.operation.speed; }));
    top(field("operation.start", [](SimulationCase& c) { return &c.operation.startX; }));
    top(field("operation.end", [](SimulationCase& c) { return &c.operation.endX; }));
    top(field("solver.integrator", [](SimulationCase& c) { return &c.solver.integrator; }));
    top(field("solver.element", [](SimulationCase& c) { return &c.solver.maxElementLength; }));
    top(field("solver.step", [](SimulationCase& c) { return &c.solver.timeStep; }));
    top(field("solver.contact", [](SimulationCase& c) { return &c.solver.contact; }));
    top(field("solver.contact stiffness",
              [](SimulationCase& c) { return &c.solver.contactStiffness; }));
    top(field("solver.mass", [](SimulationCase& c) { return &c.solver.implicitMass; }));
    top(field("solver.hht", [](SimulationCase& c) { return &c.solver.hhtAlpha; }));
    top(field("solver.output", [](SimulationCase& c) { return &c.solver.outputInterval; }));
    top(field("solver.snapshots", [](SimulationCase& c) { return &c.solver.snapshotRate; }));
    top(field("solver.window.enabled",
              [](SimulationCase& c) { return &c.solver.movingWindow.enabled; }));
    top(field("solver.window.ahead",
              [](SimulationCase& c) { return &c.solver.movingWindow.ahead; }));
    top(field("solver.window.behind",
              [](SimulationCase& c) { return &c.solver.movingWindow.behind; }));
    top(field("solver.window.attenuation",
              [](SimulationCase& c) { return &c.solver.movingWindow.attenuation; }));
    top(field("evaluation.start", [](SimulationCase& c) { return &c.evaluation.windowStart; }));
    top(field("evaluation.end", [](SimulationCase& c) { return &c.evaluation.windowEnd; }));
    top(field("evaluation.filter", [](SimulationCase& c) { return &c.evaluation.filterCutoff; }));
    top(field("evaluation.uplift", [](SimulationCase& c) { return &c.evaluation.upliftSupports; }));
    // Anything the fields above miss (a member added later): the whole case, so that undo
    // never leaves part of an edit in place.
    SimulationCase probe = after;
    for (const CaseField& f : out)
        f.copy(before, probe);
    if (db::caseToJson(probe) != db::caseToJson(before)) {
        out.clear();
        out.push_back(field("case", [](SimulationCase& c) { return &c; }));
    }
    return out;
}

CaseEditCommand::CaseEditCommand(CaseEditor* const* editor, SimulationCase before,
                                 SimulationCase after)
    : m_editor(editor),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_fields(changedFields(m_before, m_after)) {
    setText(keys().join(", "));
}

QStringList CaseEditCommand::keys() const {
    QStringList k;
    for (const CaseField& f : m_fields)
        k << f.key;
    return k;
}

void CaseEditCommand::apply(const SimulationCase& from) {
    SimulationCase c = (*m_editor)->currentCase();
    for (const CaseField& f : m_fields)
        f.copy(from, c);
    (*m_editor)->setCase(c);
}

void CaseEditCommand::undo() {
    apply(m_before);
}

void CaseEditCommand::redo() {
    if (m_first) {
        m_first = false;
        return;
    }
    apply(m_after);
}

int CaseEditCommand::id() const {
    return keys() == QStringList{"description"} ? 1 : -1;
}

bool CaseEditCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const CaseEditCommand*>(other);
    if (!o || o->keys() != keys())
        return false;
    m_after = o->m_after;
    return true;
}

}  // namespace catenaria::ui
