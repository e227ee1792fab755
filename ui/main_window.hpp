// The main window (paper section 7): menus for the everyday utilities, the "Process" (case
// editing and runs), catalogue maintenance, reports and technical utilities; a status bar.
#pragma once

#include <QMainWindow>

class QListWidget;

namespace catenaria::ui {

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);

  private:
    void buildMenus();
    void showAbout();
    QListWidget* m_cases = nullptr;
};

}  // namespace catenaria::ui
