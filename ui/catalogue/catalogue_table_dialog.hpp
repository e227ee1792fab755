// The maintenance dialog of one catalogue table (Catalogue ▸ <table>): the rows in a table view,
// the selected row in a detail form (relational fields as pickers of the rows they refer to),
// New row / Delete the selected row / Save. Columns and form fields are labelled in words with
// their unit (db::sql::fieldWords), never by their SQL names, and every field has a tooltip.
// The catalogue's CHECKs and foreign keys validate what is saved; their refusal is shown in one
// sentence and nothing is written. GUI thread.
#pragma once

#include <QString>
#include <memory>

class QDialog;
class QWidget;

namespace catenaria::db {
class Catalogue;
}

namespace catenaria::ui {

// `table` one of db::Catalogue::listableTables(); the dialog is not shown.
std::unique_ptr<QDialog> makeCatalogueTableDialog(QWidget* parent, db::Catalogue& catalogue,
                                                  const QString& table);

}  // namespace catenaria::ui
