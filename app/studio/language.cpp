#include "language.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QSettings>
#include <QTranslator>
#include <algorithm>

namespace srs::studio {

namespace {
QPointer<QTranslator> appTranslator;  ///< srs_<code>.qm, installed
QPointer<QTranslator> qtTranslator;   ///< qtbase_<code>.qm, installed when found
QString installed = QStringLiteral("en");

const QString kSettingsKey = QStringLiteral("language");

void removeTranslators() {
    for (QPointer<QTranslator>* t : {&appTranslator, &qtTranslator}) {
        if (*t) {
            QCoreApplication::removeTranslator(*t);
            delete t->data();
        }
    }
}
}  // namespace

QStringList availableLanguages() {
    QStringList codes{QStringLiteral("en")};
    const QDir dir(QString::fromLatin1(kTranslationsResource));
    for (const QString& file : dir.entryList({QStringLiteral("srs_*.qm")}, QDir::Files)) {
        const QString code = file.mid(4, file.size() - 7);
        if (!code.isEmpty() && !codes.contains(code))
            codes << code;
    }
    std::sort(codes.begin() + 1, codes.end());
    return codes;
}

QString languageName(const QString& code) {
    if (code == QLatin1String("system"))
        return QCoreApplication::translate("srs::studio::Language", "System");
    const QLocale locale(code);
    if (locale.language() == QLocale::C)
        return code;
    QString name = locale.nativeLanguageName();
    if (!name.isEmpty())
        name[0] = name[0].toUpper();
    return name.isEmpty() ? code : name;
}

QString systemLanguage() {
    const QStringList available = availableLanguages();
    for (const QString& ui : QLocale::system().uiLanguages()) {
        const QString code = ui.section(QLatin1Char('-'), 0, 0).toLower();
        if (available.contains(code))
            return code;
    }
    return QStringLiteral("en");
}

bool installLanguage(const QString& requested) {
    const QString code =
        requested == QLatin1String("system") ? systemLanguage() : requested.toLower();
    if (!availableLanguages().contains(code))
        return false;
    auto* app = QCoreApplication::instance();
    if (!app)
        return false;
    if (code == QLatin1String("en")) {
        removeTranslators();
    } else {
        auto* translator = new QTranslator(app);
        if (!translator->load(QStringLiteral("srs_") + code,
                              QString::fromLatin1(kTranslationsResource))) {
            delete translator;
            return false;
        }
        removeTranslators();
        auto* qt = new QTranslator(app);
        if (qt->load(QStringLiteral("qtbase_") + code,
                     QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
            QCoreApplication::installTranslator(qt);
            qtTranslator = qt;
        } else {
            delete qt;
        }
        QCoreApplication::installTranslator(translator);  // searched first
        appTranslator = translator;
    }
    installed = code;
    // QApplication posts LanguageChange to the top-level widgets: deliver them
    // now, so that the caller sees the new texts when this returns.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
    return true;
}

QString currentLanguage() {
    return installed;
}

QString savedLanguage() {
    const QString code = QSettings().value(kSettingsKey).toString();
    return code.isEmpty() ? QStringLiteral("system") : code;
}

void saveLanguage(const QString& code) {
    QSettings().setValue(kSettingsKey, code);
}

}  // namespace srs::studio
