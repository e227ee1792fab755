// The interface language: English (the source texts) or Spanish (the original users' language,
// resources/translations/catenaria_es.ts). Chosen in the settings ("language": "en" | "es";
// default: the system's), applied at start-up.
#pragma once

#include <QString>

class QCoreApplication;

namespace catenaria::ui {

// Installs the translator for `code` ("es"; anything else: English). Returns false when the
// translation cannot be loaded.
bool installLanguage(QCoreApplication& app, const QString& code);
// The language in the settings (or the system's).
QString settingsLanguage();
void setSettingsLanguage(const QString& code);

}  // namespace catenaria::ui
