#include "widgets/shell/Translations.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QTranslator>

#include <memory>

namespace qnav {

namespace {
// The catalogues installed now; replaced as a whole by the next installLanguage.
std::unique_ptr<QTranslator>& qnavTranslator() {
    static std::unique_ptr<QTranslator> translator;
    return translator;
}
std::unique_ptr<QTranslator>& qtTranslator() {
    static std::unique_ptr<QTranslator> translator;
    return translator;
}

/// Loads `prefix`_LANG from `directory` for `locale` into a new translator installed on the
/// application; nothing when there is no such catalogue.
std::unique_ptr<QTranslator> load(const QLocale& locale, const QString& prefix,
                                  const QString& directory) {
    auto translator = std::make_unique<QTranslator>();
    if (!translator->load(locale, prefix, QStringLiteral("_"), directory))
        return nullptr;
    QCoreApplication::installTranslator(translator.get());
    return translator;
}
}  // namespace

QStringList translatedLanguages() {
    QStringList languages;
    for (const QString& file : QDir(QStringLiteral(":/i18n")).entryList({"qnav_*.qm"})) {
        const QString code = file.mid(5, file.size() - 8);  // "qnav_de.qm" -> "de"
        if (code != QLatin1String("en"))                    // English only carries the plural forms
            languages << code;
    }
    return languages;
}

std::optional<QLocale> localeNamed(const QString& value) {
    const QLocale locale(value);
    if (value.isEmpty() || locale.language() == QLocale::C)
        return std::nullopt;  // QLocale("xx") is the C locale
    return locale;
}

LanguageChoice installLanguage(const QLocale& wanted) {
    for (auto* slot : {&qnavTranslator(), &qtTranslator()})
        if (*slot) {
            QCoreApplication::removeTranslator(slot->get());
            slot->reset();
        }
    QLocale locale = wanted;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    QLocale::setDefault(locale);
    LanguageChoice choice;
    choice.locale = locale;
    qnavTranslator() = load(locale, QStringLiteral("qnav"), QStringLiteral(":/i18n"));
    // A language QNav has no catalogue for (the C locale too) shows the English source texts:
    // with the English catalogue, which holds their plural forms ("1 episode", not "1 episode(s)").
    const bool translated = qnavTranslator() != nullptr;
    if (!translated)
        qnavTranslator() =
            load(QLocale(QLocale::English), QStringLiteral("qnav"), QStringLiteral(":/i18n"));
    qtTranslator() =
        load(locale, QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    const bool english = locale.language() == QLocale::English || locale.language() == QLocale::C;
    choice.qnavCatalogue = english || translated;
    choice.qtCatalogue = english || qtTranslator() != nullptr;
    return choice;
}

}  // namespace qnav
