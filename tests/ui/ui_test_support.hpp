// Offscreen QApplication for the ui tests, created lazily (catch_discover_tests runs the binary
// at build time without ctest's environment), and screenshots into <build>/screenshots.
#pragma once

#include <QApplication>
#include <QDir>
#include <QWidget>
#include <cstdlib>

namespace catenaria::test {

inline QApplication& application() {
    static int argc = 1;
    static char name[] = "ui_tests";
    static char* argv[] = {name, nullptr};
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    // Never destroyed: a static QApplication would be torn down after Qt's own globals (QtSql's
    // connection list), and crash at exit.
    static QApplication* app = new QApplication(argc, argv);
    return *app;
}

inline QString saveScreenshot(QWidget& w, const QString& name) {
    QDir().mkpath(CATENARIA_SCREENSHOT_DIR);
    const QString path = QString(CATENARIA_SCREENSHOT_DIR) + "/" + name + ".png";
    w.grab().save(path);
    return path;
}

}  // namespace catenaria::test
