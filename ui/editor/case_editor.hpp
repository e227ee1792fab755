// The "Process" of the paper (section 7): the case editor on tabbed pages — General, Line,
// Pantographs, Operation, Solver, Evaluation, Statics (read-only) — one widget class per page
// (ui/editor/*_page).
// Holds a copy of the case; every edit of a page updates it, re-validates it (the message is
// shown under the pages, beside the field it names, and a run is refused while it is invalid)
// and emits edited() with the case before the edit, for the undo stack.
//
// Adding a page: derive from EditorPage (load() fills it from the case, edit() emits a change)
// and call addPage(page, title) — see the constructor for the built-in ones.
#pragma once

#include <QWidget>
#include <functional>
#include <optional>
#include <vector>

#include "model/simulation_case.hpp"
#include "ui/editor/editor_page.hpp"

class QTabWidget;
class QLabel;

namespace catenaria::ui {

class GeneralPage;
class LinePage;
class PantographsPage;
class OperationPage;
class SolverPage;
class EvaluationPage;
class StaticsPage;
class WarningsBanner;

// True when `key` (a field's key, EditorPage::messageFields) names the location `message`
// starts with: it starts before or at the message's first ':'.
bool namesLocation(const QString& message, const QString& key);

class CaseEditor : public QWidget {
    Q_OBJECT
  public:
    explicit CaseEditor(QWidget* parent = nullptr);
    void setCase(const SimulationCase& c);
    // Another case (New, Open, Import): every page shows it and nothing of the one before —
    // typed text not taken, a table cell being edited (closed without writing it), the page
    // is the first one. `fitsRunToLine`: a new case, whose run range, evaluation window and
    // uplift supports follow its line (core/model/run_range.hpp) until they are edited.
    void replaceCase(const SimulationCase& c, bool fitsRunToLine = false);
    bool fitsRunToLine() const { return m_fitRunToLine; }
    void setFitsRunToLine(bool fits);
    // Input typed on the pages that the case does not hold (text in a number cell), one
    // sentence each; discardPendingInput() shows the case's values again (an Undo of that
    // typing: the case itself does not change).
    QStringList pendingInput() const;
    void discardPendingInput();
    const SimulationCase& currentCase() const { return m_case; }
    // Problems of the current case (empty when it can be run).
    QStringList problems() const;
    // Why the case must not be saved now, one sentence (empty when it may be): input on the
    // pages that the case cannot hold (text in a number cell) is on screen but not in the case,
    // so saving would store the old value while showing the new one.
    QString whyNotSaved() const;
    // The warnings shown in the banner below the tabs (core's caseWarnings of a valid case).
    WarningsBanner* warningsBanner() const { return m_warnings; }
    QTabWidget* tabs() const { return m_tabs; }
    // Adds a page as a tab (the editor takes ownership); it is loaded with the current case
    // and its changes go through the undo stack like every other edit. Returns the tab index.
    int addPage(EditorPage* page, const QString& title);
    // Takes a page added with addPage() out of the tabs and deletes it (later).
    void removePage(EditorPage* page);
    // The catalogue the pages pick wire, dropper types and pantographs from, and that decides
    // when an edit makes the case's own copy of a line or pantograph (observed, may be null).
    void setCatalogue(db::Catalogue* catalogue);
    // Read-only while a run goes: the pages cannot be edited (they can still be looked at).
    void setReadOnly(bool readOnly);
    bool isReadOnly() const { return m_readOnly; }

    LinePage* linePage() const { return m_line; }
    PantographsPage* pantographsPage() const { return m_pantographs; }
    StaticsPage* staticsPage() const { return m_statics; }
    // `base`, or "base 2", "base 3" … : the first name not taken in the catalogue table
    // ("catenaries", "pantographs").
    QString unusedName(const QString& table, const QString& base) const;

  signals:
    void edited(const catenaria::SimulationCase& before);
    void validityChanged(bool valid);
    // A sentence for the status bar (e.g. "the line is now the case's own copy").
    void notice(const QString& message);

  protected:
    // Ctrl+Z / Ctrl+Y reach the window's undo stack also while a spin box or a table cell of
    // the editor has the focus (their own line edits would otherwise take them). Spin and
    // combo boxes take the mouse wheel only when they have the focus (else the page scrolls);
    // Ctrl+PgUp / Ctrl+PgDn anywhere in the editor turn to the previous / next page, never
    // step the value of the box that has the focus.
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void commit(const EditorPage::Change& change);
    void revalidate();
    // The first edit of a catalogue catenary or pantograph that other cases use makes the
    // case's own copy: renamed after the case, so saving leaves the others as they are.
    void ownEditedComponents(const SimulationCase& before);

    SimulationCase m_case;
    bool m_loading = false;
    bool m_fitRunToLine = false;
    bool m_readOnly = false;
    db::Catalogue* m_catalogue = nullptr;
    QTabWidget* m_tabs = nullptr;
    QLabel* m_problems = nullptr;
    WarningsBanner* m_warnings = nullptr;  // caseWarnings(), amber, below the tabs
    std::vector<EditorPage*> m_pages;
    GeneralPage* m_general = nullptr;
    LinePage* m_line = nullptr;
    PantographsPage* m_pantographs = nullptr;
    OperationPage* m_operation = nullptr;
    SolverPage* m_solver = nullptr;
    EvaluationPage* m_evaluation = nullptr;
    StaticsPage* m_statics = nullptr;
};

}  // namespace catenaria::ui
