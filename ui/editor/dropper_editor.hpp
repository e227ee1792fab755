// The droppers of one span: a table (position from the span's start support [m], type from the
// catalogue, and optionally the designed contact-wire height [m] or the contact-wire pre-sag at
// the dropper [mm]; blank = from the span's pre-sag parabola; and the length as cut [m], for the
// line as built: blank = the design's computed length), rows added and removed, and a
// generator: n droppers evenly spaced with the first and last at d from the supports, or n
// droppers symmetric about mid-span at a given spacing.
//
// Contract: each edit is emitted as a change of the span shown (setSpan). A cell whose text is
// not a number changes nothing; it is framed red and reported by inputProblems().
#pragma once

#include <QWidget>
#include <functional>
#include <map>

#include "model/catenary.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace catenaria::ui {

class DropperEditor : public QWidget {
    Q_OBJECT
  public:
    using Change = std::function<void(Span&)>;
    enum Column { Position, Type, ContactHeight, Presag, CutLength, ColumnCount };
    explicit DropperEditor(QWidget* parent = nullptr);
    // Shows span `index` (0-based) of a catenary; the types offered are the catalogue's.
    void setSpan(int index, const Span* span);
    void setDropperTypes(std::vector<DropperType> types);
    int spanIndex() const { return m_index; }
    QStringList inputProblems() const;
    QTableWidget* table() const { return m_table; }

    // The generator, callable as the buttons do.
    void generateEven(int n, double fromSupports);
    void generateSymmetric(int n, double spacing);

  signals:
    void changed(const catenaria::ui::DropperEditor::Change& change);
    void inputProblemsChanged();

  private:
    void fill();
    void cellEdited(int row, int col);
    void showType();
    QString typeLabel(const DropperType& t) const;

    int m_index = -1;
    const Span* m_span = nullptr;
    bool m_loading = false;
    std::vector<DropperType> m_types;
    std::map<std::pair<int, int>, QString> m_inputProblems;
    QLabel* m_title = nullptr;
    QTableWidget* m_table = nullptr;
    QLabel* m_typeInfo = nullptr;
    QSpinBox* m_count = nullptr;
    QComboBox* m_mode = nullptr;
    QDoubleSpinBox* m_distance = nullptr;
};

}  // namespace catenaria::ui
