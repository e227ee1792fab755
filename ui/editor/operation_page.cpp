#include "ui/editor/operation_page.hpp"

#include <QDoubleSpinBox>
#include <QFormLayout>

#include "ui/editor/editor_widgets.hpp"

namespace catenaria::ui {

OperationPage::OperationPage(QWidget* parent) : EditorPage(parent) {
    auto* f = new QFormLayout(this);
    m_speed = makeSpin(0, 600, 1, " km/h", "speed",
                       tr("Train speed, km/h (EN 50318 reference cases: 250 and 300 km/h)."));
    m_start = makeSpin(-10000, 100000, 2, " m", "startPosition",
                       tr("Where the leading pantograph starts, m along the track."));
    m_end = makeSpin(-10000, 100000, 2, " m", "endPosition",
                     tr("Where the leading pantograph stops, m along the track."));
    f->addRow(tr("Speed"), m_speed);
    f->addRow(tr("Leading pantograph from"), m_start);
    f->addRow(tr("to"), m_end);
    connect(m_speed, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { edit([v](SimulationCase& c) { c.operation.speed = kmhToMs(v); }); });
    connect(m_start, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { edit([v](SimulationCase& c) { c.operation.startX = v; }); });
    connect(m_end, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { edit([v](SimulationCase& c) { c.operation.endX = v; }); });
}

void OperationPage::load(const SimulationCase& c) {
    m_speed->setValue(msToKmh(c.operation.speed));
    m_start->setValue(c.operation.startX);
    m_end->setValue(c.operation.endX);
}

std::vector<EditorPage::Field> OperationPage::messageFields() const {
    return {{"operation: speed", m_speed},
            {"operation: end", m_end},
            {"operation: the leading", m_start}};
}

}  // namespace catenaria::ui
