// Driving editor widgets as a user does, for the GUI tests: find a tab by its text, type into a
// spin box and finish the edit with Enter.
#pragma once

#include <QApplication>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QString>
#include <QTabWidget>

namespace catenaria::test {

// The index of the tab titled `text`, −1 when there is none.
inline int tabIndex(QTabWidget* tabs, const QString& text) {
    for (int i = 0; i < tabs->count(); ++i)
        if (tabs->tabText(i) == text)
            return i;
    return -1;
}

// Types `text` into a spin box's line edit and finishes the edit (Enter), as a user does.
inline void typeInto(QDoubleSpinBox* s, const QString& text) {
    s->setFocus();
    s->findChild<QLineEdit*>()->setText(text);
    QKeyEvent press(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
    QApplication::sendEvent(s, &press);
    QApplication::processEvents();
}

}  // namespace catenaria::test
