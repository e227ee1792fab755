// The table of the spans of one catenary: one row per span — length, the start support's
// contact-wire height and encumbrance, the mid-span pre-sag, the dropper positions, the steady
// arm and the messenger support. Rows are added, inserted, duplicated, deleted and repeated
// (buttons of the Line page, the context menu, shortcuts); several rows can be selected; cells
// and rows are copied and pasted as tab-separated text (to and from a spreadsheet).
//
// Contract: each edit is emitted as a change of the catenary. A cell whose text is not a number
// is not converted: the case keeps its value, the cell is framed red with its message and the
// message is one of inputProblems() until the text is corrected. markProblems() marks the cells
// that validation messages name ("span 6, dropper 3: ..." marks the droppers cell of row 6).
#pragma once

#include <QTableWidget>
#include <functional>
#include <map>

#include "model/catenary.hpp"

namespace catenaria::ui {

class SpanTable : public QTableWidget {
    Q_OBJECT
  public:
    using Change = std::function<void(Catenary&)>;
    enum Column {
        Length,
        ContactHeight,
        Encumbrance,
        Presag,
        DropperPositions,
        ArmMass,
        ArmStiffness,
        MessengerSupport,
        ColumnCount
    };
    explicit SpanTable(QWidget* parent = nullptr);
    void load(const Catenary& c);
    // Shows the catenary after an edit: rows added or removed, cells that differ rewritten;
    // cells holding text that is not valid input keep it until corrected.
    void refresh(const Catenary& c);
    QStringList inputProblems() const;
    void markProblems(const QStringList& messages);
    // The selected rows, in order (the current row when none is selected).
    std::vector<int> selectedSpans() const;

  public slots:
    void addSpan();
    void insertSpan();
    void duplicateSpans();
    void deleteSpans();
    void repeatSpans(int times);
    void copy();
    void cut();
    void paste();
    // Pastes tab-separated rows of cells at the current cell; rows beyond the last span add
    // spans like the last one.
    void pasteText(const QString& text);

  signals:
    void changed(const catenaria::ui::SpanTable::Change& change);
    void inputProblemsChanged();

  protected:
    void contextMenuEvent(QContextMenuEvent* e) override;

  private:
    void cellEdited(int row, int col);
    // Applies the cell's text to the span; false (and *problem set) when it is not valid input.
    static bool applyCell(Span& s, int col, const QString& text, QString* problem);
    QString cellText(const Span& s, int col) const;
    void setRowsSelected(int first, int count);
    bool m_loading = false;
    std::map<std::pair<int, int>, QString> m_inputProblems;  // (row, col) → message
    QString m_pasteProblem;  // the last paste refused, until the next edit
    int m_spanCount = 0;
    bool m_sized = false;
};

// A number typed by a user: '.' decimal point, a leading '-' or '−' (U+2212), surrounding
// spaces; anything else is not a number (returns false, never a silent 0 or −1).
bool parseNumber(const QString& text, double* value);

// True when the span's pre-sag is given dropper by dropper (the span table shows "per
// dropper" instead of its mid-span value).
bool presagPerDropper(const Span& s);

}  // namespace catenaria::ui
