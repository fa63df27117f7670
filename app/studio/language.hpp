#pragma once
// The studio's user-interface language: the translations built into the
// library (translations/srs_<code>.ts, embedded as :/srs/i18n/srs_<code>.qm)
// installed at run time. Every view re-sets its texts on
// QEvent::LanguageChange, so a switch is applied at once (docs/translations.md).
#include <QString>
#include <QStringList>

namespace srs::studio {

/// The resource folder of the compiled translations.
inline constexpr const char* kTranslationsResource = ":/srs/i18n";

/// The languages the studio speaks: "en" (the source texts) and every
/// embedded srs_<code>.qm, sorted.
[[nodiscard]] QStringList availableLanguages();

/// The language's own name ("English", "Deutsch"); "system" is "System"
/// in the current language.
[[nodiscard]] QString languageName(const QString& code);

/// The language "system" stands for: the first of the system's UI languages
/// the studio has, else "en".
[[nodiscard]] QString systemLanguage();

/// Installs `code` ("en", "de", ..., or "system") for the whole application:
/// one QTranslator for the studio plus Qt's own qtbase_<code>.qm when the
/// system has it (QLibraryInfo::TranslationsPath). The LanguageChange events
/// are delivered before it returns. False (nothing changed) for an unknown
/// code or a translation that cannot be loaded.
bool installLanguage(const QString& code);

/// The installed language, resolved ("en", "de", ...; never "system").
[[nodiscard]] QString currentLanguage();

/// The choice kept in QSettings ("language"): a code or "system" (default).
[[nodiscard]] QString savedLanguage();
void saveLanguage(const QString& code);

}  // namespace srs::studio
