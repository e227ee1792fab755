// One undo step per user edit (issue 22, item 3), as Subsurface's edit commands do: a command
// holds the fields of the case that the edit changed (speed, one span's length, the contact
// wire of catenary 1, …) with their values before and after, and undo / redo write those
// fields only into the editor's case as it is then. Fields the edit did not touch keep what
// they have — also what changed outside the undo stack (a name given by Save as, the case's
// own copy of a line made on Save).
//
// The command reaches the editor through the window's pointer: a language change rebuilds
// the editor and keeps the undo history.
#pragma once

#include <QUndoCommand>
#include <functional>
#include <vector>

#include "model/simulation_case.hpp"

namespace catenaria::ui {

class CaseEditor;

// A field of a case: copies its value from one case into another (nothing when the other has
// no such field, e.g. a span it does not have).
struct CaseField {
    QString key;  // "operation.speed", "catenary 1, span 6.length", …
    std::function<void(const SimulationCase& from, SimulationCase& to)> copy;
};

// The fields in which `before` and `after` differ, as finely as their shapes allow (a span's
// length when the spans are the same in number, the list of spans when one was added).
std::vector<CaseField> changedFields(const SimulationCase& before, const SimulationCase& after);

class CaseEditCommand : public QUndoCommand {
  public:
    CaseEditCommand(CaseEditor* const* editor, SimulationCase before, SimulationCase after);
    void undo() override;
    void redo() override;
    // Typing in the description: one step for the text typed at a stretch.
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;
    // The keys of the fields this edit changed (for tests and the command's text).
    QStringList keys() const;
    bool isEmpty() const { return m_fields.empty(); }

  private:
    void apply(const SimulationCase& from);
    CaseEditor* const* m_editor;
    SimulationCase m_before, m_after;
    std::vector<CaseField> m_fields;
    bool m_first = true;  // the edit is already in the editor when it is pushed
};

}  // namespace catenaria::ui
