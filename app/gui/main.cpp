// catenaria: the desktop application.
#include <QApplication>

#include "ui/main_window.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Catenaria");
    QApplication::setApplicationName("Catenaria");
    catenaria::ui::MainWindow w;
    w.show();
    return QApplication::exec();
}
