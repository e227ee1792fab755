#include "ui/case_editor.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPainterPath>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "dynamics/system.hpp"
#include "dynamics/time_integrator.hpp"
#include "model/validation.hpp"
#include "statics/line_statics.hpp"

namespace catenaria::ui {
namespace {

QDoubleSpinBox* spin(double lo, double hi, int decimals, const QString& suffix, const char* name) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setObjectName(name);
    s->setKeyboardTracking(false);
    return s;
}

QString joinNumbers(const std::vector<double>& v) {
    QStringList s;
    for (double x : v)
        s << QString::number(x);
    return s.join(", ");
}

std::vector<double> parseNumbers(const QString& text, bool* ok) {
    std::vector<double> out;
    *ok = true;
    for (const QString& p : text.split(',', Qt::SkipEmptyParts)) {
        bool good = false;
        const double v = p.trimmed().toDouble(&good);
        if (!good)
            *ok = false;
        out.push_back(v);
    }
    return out;
}

}  // namespace

CaseEditor::CaseEditor(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName("caseTabs");
    m_tabs->addTab(buildGeneral(), tr("General"));
    m_tabs->addTab(buildLine(), tr("Line"));
    m_tabs->addTab(buildPantographs(), tr("Pantographs"));
    m_tabs->addTab(buildOperation(), tr("Operation"));
    m_tabs->addTab(buildSolver(), tr("Solver"));
    m_tabs->addTab(buildEvaluation(), tr("Evaluation"));
    layout->addWidget(m_tabs);
    m_problems = new QLabel(this);
    m_problems->setObjectName("caseProblems");
    m_problems->setWordWrap(true);
    m_problems->setStyleSheet("color: #b00020;");
    layout->addWidget(m_problems);
}

QWidget* CaseEditor::buildGeneral() {
    auto* w = new QWidget;
    auto* f = new QFormLayout(w);
    m_name = new QLineEdit;
    m_name->setObjectName("caseName");
    m_description = new QPlainTextEdit;
    m_description->setObjectName("caseDescription");
    m_description->setPlaceholderText(
        tr("A description good enough to find this calculation again."));
    f->addRow(tr("Name"), m_name);
    f->addRow(tr("Description"), m_description);
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        commit([this](SimulationCase& c) { c.name = m_name->text().toStdString(); });
    });
    connect(m_description, &QPlainTextEdit::textChanged, this, [this] {
        commit([this](SimulationCase& c) {
            c.description = m_description->toPlainText().toStdString();
        });
    });
    return w;
}

QWidget* CaseEditor::buildLine() {
    auto* w = new QWidget;
    auto* v = new QVBoxLayout(w);
    auto* f = new QFormLayout;
    m_catenary = new QComboBox;
    m_catenary->setObjectName("catenarySelector");
    m_cwTension = spin(100, 100000, 0, " N", "contactTension");
    m_mwTension = spin(100, 100000, 0, " N", "messengerTension");
    m_alpha = spin(0, 10, 4, " 1/s", "rayleighAlpha");
    m_beta = spin(0, 0.1, 6, " s", "rayleighBeta");
    f->addRow(tr("Catenary"), m_catenary);
    f->addRow(tr("Contact wire tension"), m_cwTension);
    f->addRow(tr("Messenger wire tension"), m_mwTension);
    f->addRow(tr("Rayleigh α"), m_alpha);
    f->addRow(tr("Rayleigh β"), m_beta);
    v->addLayout(f);
    m_spans = new QTableWidget(0, 7);
    m_spans->setObjectName("spanTable");
    m_spans->setHorizontalHeaderLabels(
        {tr("length [m]"), tr("CW height [m]"), tr("encumbrance [m]"), tr("pre-sag [m]"),
         tr("droppers: positions [m]"), tr("steady arm: mass [kg], stiffness [N/m]"),
         tr("messenger support [N/m]")});
    m_spans->horizontalHeader()->setSectionResizeMode(4, QHeaderView::Stretch);
    v->addWidget(m_spans, 2);
    m_elevation = new LineElevationView;
    m_elevation->setObjectName("lineElevation");
    v->addWidget(m_elevation, 1);
    auto current = [this](SimulationCase& c) -> Catenary& {
        return c.catenaries.at(
            std::clamp(m_catenary->currentIndex(), 0, static_cast<int>(c.catenaries.size()) - 1));
    };
    connect(m_catenary, &QComboBox::currentIndexChanged, this, [this] {
        if (m_loading)
            return;
        m_loading = true;
        load();
        m_loading = false;
    });
    connect(m_cwTension, &QDoubleSpinBox::valueChanged, this, [=, this](double t) {
        commit([&](SimulationCase& c) { current(c).contactWire.tension = t; });
    });
    connect(m_mwTension, &QDoubleSpinBox::valueChanged, this, [=, this](double t) {
        commit([&](SimulationCase& c) { current(c).messengerWire.tension = t; });
    });
    connect(m_alpha, &QDoubleSpinBox::valueChanged, this, [=, this](double t) {
        commit([&](SimulationCase& c) { current(c).rayleighAlpha = t; });
    });
    connect(m_beta, &QDoubleSpinBox::valueChanged, this, [=, this](double t) {
        commit([&](SimulationCase& c) { current(c).rayleighBeta = t; });
    });
    connect(m_spans, &QTableWidget::cellChanged, this, [=, this](int row, int col) {
        if (m_loading)
            return;
        const QString text = m_spans->item(row, col)->text();
        commit([&](SimulationCase& c) {
            Catenary& cat = current(c);
            if (row >= static_cast<int>(cat.spans.size()))
                return;
            Span& s = cat.spans[row];
            bool ok = true;
            const std::vector<double> v = parseNumbers(text, &ok);
            const double x = v.empty() ? 0.0 : v.front();
            switch (col) {
                case 0:
                    s.length = x;
                    break;
                case 1:
                    s.start.contactHeight = x;
                    break;
                case 2:
                    s.start.encumbrance = x;
                    break;
                case 3:
                    s.presag = x;
                    break;
                case 4: {
                    const DropperType type =
                        s.droppers.empty() ? DropperType{} : s.droppers.front().type;
                    s.droppers.clear();
                    for (double p : v)
                        s.droppers.push_back({p, type});
                    break;
                }
                case 5:
                    s.start.steadyArm.mass = v.size() > 0 ? v[0] : 0.0;
                    s.start.steadyArm.stiffness = v.size() > 1 ? v[1] : 0.0;
                    break;
                case 6:
                    s.start.messengerSupport.fixed = text.trimmed() == tr("fixed");
                    s.start.messengerSupport.stiffness = s.start.messengerSupport.fixed ? 0.0 : x;
                    break;
            }
            if (!ok)
                s.length = -1.0;  // shown as invalid until corrected
        });
    });
    return w;
}

QWidget* CaseEditor::buildPantographs() {
    auto* w = new QWidget;
    auto* v = new QVBoxLayout(w);
    m_pantos = new QTableWidget(0, 6);
    m_pantos->setObjectName("pantographTable");
    m_pantos->setHorizontalHeaderLabels({tr("pantograph"), tr("offset [m]"), tr("masses [kg]"),
                                         tr("springs [N/m]"), tr("dampers [N·s/m]"),
                                         tr("static force [N]")});
    m_pantos->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    v->addWidget(m_pantos);
    auto* pick = new QHBoxLayout;
    m_pantoPicker = new QComboBox;
    m_pantoPicker->setObjectName("pantographPicker");
    auto* use = new QPushButton(tr("Use for the selected pantograph"));
    use->setObjectName("usePantograph");
    pick->addWidget(new QLabel(tr("From the catalogue:")));
    pick->addWidget(m_pantoPicker, 1);
    pick->addWidget(use);
    v->addLayout(pick);
    connect(use, &QPushButton::clicked, this, [this] {
        if (!m_pantoSource)
            return;
        const auto p = m_pantoSource(m_pantoPicker->currentText());
        if (!p)
            return;
        const int row = std::max(0, m_pantos->currentRow());
        commit([&](SimulationCase& c) {
            if (row < static_cast<int>(c.train.size()))
                c.train[row].type = *p;
        });
        fillPantographs();
    });
    auto* add = new QPushButton(tr("Add a pantograph like the last one"));
    auto* remove = new QPushButton(tr("Remove the last pantograph"));
    auto* row = new QHBoxLayout;
    row->addWidget(add);
    row->addWidget(remove);
    row->addStretch();
    v->addLayout(row);
    connect(add, &QPushButton::clicked, this, [this] {
        commit([](SimulationCase& c) {
            if (c.train.empty())
                return;
            TrainPantograph p = c.train.back();
            p.offset += 20.0;
            c.train.push_back(p);
        });
        fillPantographs();
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        commit([](SimulationCase& c) {
            if (c.train.size() > 1)
                c.train.pop_back();
        });
        fillPantographs();
    });
    connect(m_pantos, &QTableWidget::cellChanged, this, [this](int row, int col) {
        if (m_loading || col == 0)
            return;
        bool ok = true;
        const std::vector<double> v = parseNumbers(m_pantos->item(row, col)->text(), &ok);
        commit([&](SimulationCase& c) {
            if (row >= static_cast<int>(c.train.size()))
                return;
            auto& p = c.train[row];
            switch (col) {
                case 1:
                    p.offset = v.empty() ? 0.0 : v[0];
                    break;
                case 2:
                    p.type.masses = v;
                    break;
                case 3:
                    p.type.stiffness = v;
                    break;
                case 4:
                    p.type.damping = v;
                    break;
                case 5:
                    p.type.staticForce = v.empty() ? 0.0 : v[0];
                    break;
            }
            if (!ok)
                p.type.staticForce = -1.0;
        });
    });
    return w;
}

QWidget* CaseEditor::buildOperation() {
    auto* w = new QWidget;
    auto* f = new QFormLayout(w);
    m_speed = spin(0, 600, 1, " km/h", "speed");
    m_start = spin(-10000, 100000, 2, " m", "startPosition");
    m_end = spin(-10000, 100000, 2, " m", "endPosition");
    f->addRow(tr("Speed"), m_speed);
    f->addRow(tr("Leading pantograph from"), m_start);
    f->addRow(tr("to"), m_end);
    connect(m_speed, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        commit([&](SimulationCase& c) { c.operation.speed = kmhToMs(v); });
    });
    connect(m_start, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { commit([&](SimulationCase& c) { c.operation.startX = v; }); });
    connect(m_end, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { commit([&](SimulationCase& c) { c.operation.endX = v; }); });
    return w;
}

QWidget* CaseEditor::buildSolver() {
    auto* w = new QWidget;
    auto* f = new QFormLayout(w);
    m_integrator = new QComboBox;
    m_integrator->setObjectName("integrator");
    m_integrator->addItems(
        {tr("implicit (Newmark / HHT-α)"), tr("explicit (central differences)")});
    m_element = spin(0.01, 5, 3, " m", "elementLength");
    m_step = spin(0, 10, 4, " ms", "timeStep");
    m_step->setSpecialValueText(tr("automatic (0.9 × stable step)"));
    m_stable = new QLabel(tr("stable step of the explicit integrator: not computed"));
    m_stable->setObjectName("stableStep");
    auto* compute = new QPushButton(tr("Compute the stable step"));
    compute->setObjectName("computeStableStep");
    m_contact = new QComboBox;
    m_contact->setObjectName("contactMethod");
    m_contact->addItems({tr("penalty"), tr("Lagrange multipliers")});
    m_kc = spin(1, 1e7, 0, " N/m", "contactStiffness");
    m_hht = spin(-0.3333, 0, 3, "", "hhtAlpha");
    m_snapshots = spin(0, 200, 1, " per s", "snapshotRate");
    m_output = spin(0, 1000, 3, " ms", "outputInterval");
    m_output->setSpecialValueText(tr("every step"));
    f->addRow(tr("Integrator"), m_integrator);
    f->addRow(tr("Maximum element length"), m_element);
    f->addRow(tr("Time step"), m_step);
    f->addRow(compute, m_stable);
    f->addRow(tr("Contact"), m_contact);
    f->addRow(tr("Penalty stiffness"), m_kc);
    f->addRow(tr("HHT α (0 = average acceleration)"), m_hht);
    f->addRow(tr("Wire snapshots (animation)"), m_snapshots);
    f->addRow(tr("Output sampling of heights and uplifts"), m_output);
    connect(m_output, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        commit([&](SimulationCase& c) { c.solver.outputInterval = v * 1e-3; });
    });
    connect(m_integrator, &QComboBox::currentIndexChanged, this, [this](int i) {
        commit([&](SimulationCase& c) {
            c.solver.integrator = i == 1 ? Integrator::Explicit : Integrator::Implicit;
        });
    });
    connect(m_element, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        commit([&](SimulationCase& c) { c.solver.maxElementLength = v; });
    });
    connect(m_step, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { commit([&](SimulationCase& c) { c.solver.timeStep = v * 1e-3; }); });
    connect(m_contact, &QComboBox::currentIndexChanged, this, [this](int i) {
        commit([&](SimulationCase& c) {
            c.solver.contact = i == 1 ? ContactMethod::Lagrange : ContactMethod::Penalty;
        });
    });
    connect(m_kc, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        commit([&](SimulationCase& c) { c.solver.contactStiffness = v; });
    });
    connect(m_hht, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { commit([&](SimulationCase& c) { c.solver.hhtAlpha = v; }); });
    connect(m_snapshots, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { commit([&](SimulationCase& c) { c.solver.snapshotRate = v; }); });
    connect(compute, &QPushButton::clicked, this, [this] {
        try {
            SimulationCase c = m_case;
            const auto st = statics::solveLineStatics(c);
            const dynamics::System sys(c, st, MassMatrix::Lumped);
            m_stable->setText(tr("stable step of the explicit integrator: %1 ms")
                                  .arg(dynamics::stableTimeStep(sys) * 1e3, 0, 'f', 4));
        } catch (const std::exception& e) {
            m_stable->setText(QString::fromUtf8(e.what()));
        }
    });
    return w;
}

QWidget* CaseEditor::buildEvaluation() {
    auto* w = new QWidget;
    auto* f = new QFormLayout(w);
    m_winStart = spin(-10000, 100000, 1, " m", "windowStart");
    m_winEnd = spin(-10000, 100000, 1, " m", "windowEnd");
    m_filter = spin(0.1, 500, 1, " Hz", "filterCutoff");
    f->addRow(tr("Evaluation window from"), m_winStart);
    f->addRow(tr("to"), m_winEnd);
    f->addRow(tr("Low-pass filter (4th-order Butterworth, zero phase)"), m_filter);
    connect(m_winStart, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { commit([&](SimulationCase& c) { c.evaluation.windowStart = v; }); });
    connect(m_winEnd, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { commit([&](SimulationCase& c) { c.evaluation.windowEnd = v; }); });
    connect(m_filter, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        commit([&](SimulationCase& c) { c.evaluation.filterCutoff = v; });
    });
    return w;
}

void CaseEditor::setPantographCatalogue(const QStringList& names, PantographSource source) {
    m_pantoPicker->clear();
    m_pantoPicker->addItems(names);
    m_pantoSource = std::move(source);
}

void CaseEditor::setCase(const SimulationCase& c) {
    m_case = c;
    m_loading = true;
    m_catenary->clear();
    for (std::size_t i = 0; i < c.catenaries.size(); ++i)
        m_catenary->addItem(
            tr("%1: %2").arg(i + 1).arg(QString::fromStdString(c.catenaries[i].name)));
    load();
    m_loading = false;
    revalidate();
}

void CaseEditor::load() {
    const SimulationCase& c = m_case;
    m_name->setText(QString::fromStdString(c.name));
    if (m_description->toPlainText() != QString::fromStdString(c.description))
        m_description->setPlainText(QString::fromStdString(c.description));
    if (!c.catenaries.empty()) {
        const Catenary& cat = c.catenaries.at(
            std::clamp(m_catenary->currentIndex(), 0, static_cast<int>(c.catenaries.size()) - 1));
        m_cwTension->setValue(cat.contactWire.tension);
        m_mwTension->setValue(cat.messengerWire.tension);
        m_alpha->setValue(cat.rayleighAlpha);
        m_beta->setValue(cat.rayleighBeta);
    }
    fillSpans();
    fillPantographs();
    m_speed->setValue(msToKmh(c.operation.speed));
    m_start->setValue(c.operation.startX);
    m_end->setValue(c.operation.endX);
    m_integrator->setCurrentIndex(c.solver.integrator == Integrator::Explicit ? 1 : 0);
    m_element->setValue(c.solver.maxElementLength);
    m_step->setValue(c.solver.timeStep * 1e3);
    m_contact->setCurrentIndex(c.solver.contact == ContactMethod::Lagrange ? 1 : 0);
    m_kc->setValue(c.solver.contactStiffness);
    m_hht->setValue(c.solver.hhtAlpha);
    m_snapshots->setValue(c.solver.snapshotRate);
    m_output->setValue(c.solver.outputInterval * 1e3);
    m_winStart->setValue(c.evaluation.windowStart);
    m_winEnd->setValue(c.evaluation.windowEnd);
    m_filter->setValue(c.evaluation.filterCutoff);
    m_elevation->setCase(&m_case);
}

void CaseEditor::fillSpans() {
    const bool was = m_loading;
    m_loading = true;
    m_spans->setRowCount(0);
    if (!m_case.catenaries.empty()) {
        const Catenary& cat = m_case.catenaries.at(std::clamp(
            m_catenary->currentIndex(), 0, static_cast<int>(m_case.catenaries.size()) - 1));
        m_spans->setRowCount(static_cast<int>(cat.spans.size()));
        for (int r = 0; r < static_cast<int>(cat.spans.size()); ++r) {
            const Span& s = cat.spans[r];
            std::vector<double> pos;
            for (const auto& d : s.droppers)
                pos.push_back(d.position);
            const QStringList cells = {
                QString::number(s.length),
                QString::number(s.start.contactHeight),
                QString::number(s.start.encumbrance),
                QString::number(s.presag),
                joinNumbers(pos),
                s.start.steadyArm.mass || s.start.steadyArm.stiffness
                    ? QString("%1, %2").arg(s.start.steadyArm.mass).arg(s.start.steadyArm.stiffness)
                    : QString(),
                s.start.messengerSupport.fixed
                    ? tr("fixed")
                    : QString::number(s.start.messengerSupport.stiffness)};
            for (int col = 0; col < cells.size(); ++col)
                m_spans->setItem(r, col, new QTableWidgetItem(cells[col]));
        }
    }
    m_spans->resizeColumnsToContents();
    m_loading = was;
}

void CaseEditor::fillPantographs() {
    const bool was = m_loading;
    m_loading = true;
    m_pantos->setRowCount(static_cast<int>(m_case.train.size()));
    for (int r = 0; r < static_cast<int>(m_case.train.size()); ++r) {
        const auto& p = m_case.train[r];
        const QStringList cells = {
            QString::fromStdString(p.type.name), QString::number(p.offset),
            joinNumbers(p.type.masses),          joinNumbers(p.type.stiffness),
            joinNumbers(p.type.damping),         QString::number(p.type.staticForce)};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            if (col == 0)
                item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            m_pantos->setItem(r, col, item);
        }
    }
    m_loading = was;
}

void CaseEditor::commit(const std::function<void(SimulationCase&)>& change) {
    if (m_loading)
        return;
    const SimulationCase before = m_case;
    change(m_case);
    m_elevation->setCase(&m_case);
    revalidate();
    emit edited(before);
}

QStringList CaseEditor::problems() const {
    QStringList out;
    for (const auto& p : validateCase(m_case))
        out << QString::fromStdString(p);
    return out;
}

void CaseEditor::revalidate() {
    const QStringList p = problems();
    m_problems->setText(p.isEmpty() ? QString() : tr("Cannot run: %1").arg(p.join("\n")));
    // Each message also marks the field it names (red frame, the message as its tooltip) and
    // the tab that holds it.
    const std::vector<std::pair<QString, QWidget*>> fields = {
        {"operation: speed", m_speed},
        {"operation: end", m_end},
        {"operation: the leading", m_start},
        {"solver: maximum element", m_element},
        {"solver: time step", m_step},
        {"solver: the implicit", m_step},
        {"solver: penalty", m_kc},
        {"solver: HHT", m_hht},
        {"solver: snapshot", m_snapshots},
        {"solver: output", m_output},
        {"evaluation: the window", m_winEnd},
        {"evaluation: filter", m_filter},
        {", contact wire: tension", m_cwTension},
        {", messenger wire: tension", m_mwTension},
        {"Rayleigh α", m_alpha},
        {"Rayleigh β", m_beta},
        {", span ", m_spans},
        {"pantograph ", m_pantos},
        {"train:", m_pantos}};
    for (const auto& [key, w] : fields) {
        w->setStyleSheet(QString());
        w->setToolTip(QString());
    }
    for (int t = 0; t < m_tabs->count(); ++t)
        m_tabs->tabBar()->setTabTextColor(t, QColor());
    for (const QString& msg : p)
        for (const auto& [key, w] : fields)
            if (msg.contains(key)) {
                w->setStyleSheet("border: 1px solid #b00020;");
                w->setToolTip(msg);
                for (int t = 0; t < m_tabs->count(); ++t)
                    if (m_tabs->widget(t)->isAncestorOf(w))
                        m_tabs->tabBar()->setTabTextColor(t, QColor("#b00020"));
                break;
            }
    emit validityChanged(p.isEmpty());
}

void LineElevationView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), Qt::white);
    if (!m_case || m_case->catenaries.empty())
        return;
    double x0 = 1e300, x1 = -1e300, h0 = 1e300, h1 = -1e300;
    for (const auto& c : m_case->catenaries) {
        const auto sx = c.supportPositions();
        x0 = std::min(x0, sx.front());
        x1 = std::max(x1, sx.back());
        for (std::size_t s = 0; s < sx.size(); ++s) {
            h0 = std::min(h0, c.support(s).contactHeight - 0.1);
            h1 = std::max(h1, c.support(s).contactHeight + c.support(s).encumbrance + 0.1);
        }
    }
    if (!(x1 > x0) || !(h1 > h0))
        return;
    auto X = [&](double x) { return 20 + (width() - 40) * (x - x0) / (x1 - x0); };
    auto Y = [&](double h) { return height() - 20 - (height() - 40) * (h - h0) / (h1 - h0); };
    const QColor colours[] = {QColor(20, 70, 160), QColor(170, 50, 30)};
    for (std::size_t k = 0; k < m_case->catenaries.size(); ++k) {
        const Catenary& c = m_case->catenaries[k];
        const auto sx = c.supportPositions();
        QPainterPath cw, mw;
        for (std::size_t s = 0; s < sx.size(); ++s) {
            const Support& sup = c.support(s);
            p.setPen(QPen(Qt::gray, 1));
            p.drawLine(QPointF(X(sx[s]), Y(h0)),
                       QPointF(X(sx[s]), Y(sup.contactHeight + sup.encumbrance)));
            const QPointF a(X(sx[s]), Y(sup.contactHeight)),
                m(X(sx[s]), Y(sup.contactHeight + sup.encumbrance));
            if (s == 0)
                cw.moveTo(a), mw.moveTo(m);
            if (s < c.spans.size()) {
                const Span& span = c.spans[s];
                const Support& next = c.support(s + 1);
                for (const auto& d : span.droppers) {
                    const double xi = d.position / span.length;
                    const double hc = sup.contactHeight +
                                      (next.contactHeight - sup.contactHeight) * xi -
                                      4 * span.presag * xi * (1 - xi);
                    const double hm0 = sup.contactHeight + sup.encumbrance,
                                 hm1 = next.contactHeight + next.encumbrance;
                    const double hm = hm0 + (hm1 - hm0) * xi -
                                      4.0 * 0.5 * std::min(sup.encumbrance, next.encumbrance) * xi *
                                          (1 - xi) * 1.2;
                    p.setPen(QPen(QColor(150, 150, 150), 1));
                    p.drawLine(QPointF(X(sx[s] + d.position), Y(hc)),
                               QPointF(X(sx[s] + d.position), Y(std::max(hc + 0.05, hm))));
                    cw.lineTo(X(sx[s] + d.position), Y(hc));
                    mw.lineTo(X(sx[s] + d.position), Y(std::max(hc + 0.05, hm)));
                }
                cw.lineTo(X(sx[s + 1]), Y(next.contactHeight));
                mw.lineTo(X(sx[s + 1]), Y(next.contactHeight + next.encumbrance));
            }
        }
        p.setPen(QPen(colours[k % 2], 2));
        p.drawPath(cw);
        p.setPen(QPen(colours[k % 2].lighter(140), 1.5));
        p.drawPath(mw);
    }
    p.setPen(Qt::black);
    p.drawText(QPointF(24, 16), tr("Elevation of the line (messenger sag schematic)"));
}

}  // namespace catenaria::ui
