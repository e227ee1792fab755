#include "ui/main_window.hpp"

#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "catenaria/version.hpp"
#include "db/case_json.hpp"

namespace catenaria::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("Catenaria — pantograph–catenary interaction"));
    resize(1100, 700);
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    auto* title = new QLabel(tr("<h2>Catenaria</h2><p>Bundled cases:</p>"), central);
    layout->addWidget(title);
    m_cases = new QListWidget(central);
    m_cases->setObjectName("bundledCases");
    m_cases->addItems(db::bundledCaseNames());
    layout->addWidget(m_cases);
    setCentralWidget(central);
    buildMenus();
    statusBar()->showMessage(tr("Ready"));
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
    quit->setShortcut(QKeySequence::Quit);
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(tr("Cu&t"))->setShortcut(QKeySequence::Cut);
    edit->addAction(tr("&Copy"))->setShortcut(QKeySequence::Copy);
    edit->addAction(tr("&Paste"))->setShortcut(QKeySequence::Paste);
    menuBar()->addMenu(tr("&Catalogue"));
    menuBar()->addMenu(tr("&Reports"));
    menuBar()->addMenu(tr("&Tools"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Catenaria"), this, &MainWindow::showAbout);
    QToolBar* tb = addToolBar(tr("Main"));
    tb->setObjectName("mainToolBar");
    tb->addAction(quit);
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About Catenaria"),
                       tr("<b>Catenaria</b> %1<br>Pantograph–catenary dynamic interaction, after "
                          "the INDICA tool (Benet et al.).")
                           .arg(QString::fromUtf8(kVersionString)));
}

}  // namespace catenaria::ui
