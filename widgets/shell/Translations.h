#pragma once
// The GUI's language: QNav's catalogue (resources/translations, built into the program by
// qt_add_translations) and Qt's own (the standard dialogs' buttons, from Debian's
// qt6-translations-l10n), chosen by `--lang` or else by the system locale (LANG, LC_ALL,
// LC_MESSAGES). Numbers shown in the GUI follow the same locale; the files QNav writes never do.

#include <QLocale>
#include <QString>
#include <QStringList>
#include <optional>

namespace qnav {

struct LanguageChoice {
    QLocale locale;              ///< becomes QLocale's default
    bool qnavCatalogue = false;  ///< QNav's texts are translated (or English, which needs none)
    bool qtCatalogue = false;    ///< Qt's own texts are translated
};

/// The languages QNav ships a catalogue for, as ISO 639 codes ("de"); English is the source.
QStringList translatedLanguages();

/// The locale `--lang VALUE` names ("de", "de_DE", "en"), or nothing when VALUE names no language.
std::optional<QLocale> localeNamed(const QString& value);

/// Installs the catalogues for `locale` on the running application (replacing any installed by
/// an earlier call) and makes it QLocale's default, without group separators ("1200 mm", and
/// "0,25" in German). Call before creating any window.
LanguageChoice installLanguage(const QLocale& locale);

}  // namespace qnav
