// The main window, offscreen: menus present, bundled cases listed, a screenshot saved.
#include <QFileInfo>
#include <QImage>
#include <QListWidget>
#include <QMenuBar>
#include <catch2/catch.hpp>

#include "ui/main_window.hpp"
#include "ui/ui_test_support.hpp"

TEST_CASE("the main window shows its menus and the bundled cases", "[ui]") {
    catenaria::test::application();
    catenaria::ui::MainWindow w;
    w.show();
    QStringList menus;
    for (QAction* a : w.menuBar()->actions())
        menus << a->text().remove('&');
    CHECK(menus == QStringList({"File", "Edit", "Catalogue", "Reports", "Tools", "Help"}));
    auto* cases = w.findChild<QListWidget*>("bundledCases");
    REQUIRE(cases);
    CHECK(cases->count() >= 2);
    const QString shot = catenaria::test::saveScreenshot(w, "main_window");
    const QImage img(shot);
    REQUIRE(!img.isNull());
    CHECK(img.width() > 500);
}
