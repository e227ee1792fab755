// JSON of a four-bar linkage (docs/linkage.md): the geometry, points and inertias of
// core/linkage/four_bar.hpp, in SI units and radians. Used by `catenaria-cli linkage` and the
// catalogue's linkages table.
#pragma once

#include <QJsonObject>
#include <QStringList>

#include "linkage/four_bar.hpp"

namespace catenaria::db {

QJsonObject linkageToJson(const linkage::Linkage& l);
// Reads every field; problems (missing or non-numeric fields) go to *errors, one sentence each.
linkage::Linkage linkageFromJson(const QJsonObject& o, QStringList* errors);

}  // namespace catenaria::db
