// The GUI started in German shows no English. The German catalogue
// (resources/translations/qnav_de.ts) is complete and keeps every placeholder; then the window in
// run mode, replay and edit mode, its menus, tool tips, docks, tables and charts, and the dialogs
// it opens, are read widget by widget, and no text may contain a word that only English uses:
// a word of QNav's English texts that no German translation uses either. A string that skips
// tr(), or a core text the GUI does not look up, shows up there by its English words.
#include "core/config/ParamRegistry.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/editor/MazeEditor.h"
#include "widgets/session/RunPresenter.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/Translations.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLegendMarker>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSet>
#include <QTabBar>
#include <QTextDocument>
#include <QTextEdit>
#include <QTimer>
#include <QXmlStreamReader>
#include <QtTest>

#include <functional>

using namespace qnav;

namespace {

/// One message of a catalogue: its English source and the translation (or plural forms).
struct Message {
    QString context;
    QString source;
    QStringList translations;  ///< one, or the plural forms
    bool unfinished = false;
};

QList<Message> readCatalogue(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QList<Message> messages;
    QXmlStreamReader xml(&file);
    QString context;
    Message message;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            message = Message{context, {}, {}, false};
        } else if (name == QLatin1String("source")) {
            message.source = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            message.unfinished = !xml.attributes().value("type").isEmpty();
            // A plural message's forms are its children; a plain one's text is the element's.
            QString text;
            while (!(xml.isEndElement() && xml.name() == QLatin1String("translation"))) {
                xml.readNext();
                if (xml.isCharacters())
                    text += xml.text();
                else if (xml.isStartElement() && xml.name() == QLatin1String("numerusform"))
                    message.translations << xml.readElementText();
            }
            if (message.translations.isEmpty())
                message.translations << text;
            messages << message;
        }
    }
    return messages;
}

/// The placeholders of a text, sorted: "%1", "%L2", "%n".
QStringList placeholders(const QString& text) {
    static const QRegularExpression pattern(QStringLiteral("%(L?\\d|n)"));
    QStringList found;
    for (const auto& match : pattern.globalMatch(text))
        found << match.captured(0);
    found.sort();
    return found;
}

/// The words a reader sees in `text`, in lower case: no markup, no keys (tau_decay), no paths or
/// file patterns, no command lines; only words of three letters or more.
QStringList wordsOf(QString text) {
    static const QRegularExpression code(QStringLiteral("<tt>.*?</tt>"));
    static const QRegularExpression markup(QStringLiteral("<[^>]*>|&[a-z]+;"));
    static const QRegularExpression keys(
        QStringLiteral("\\S*[_/*]\\S*|\\S+\\.(json|csv|png|svg|maz|map|txt)\\b|qnav-cli[^.;)]*"));
    static const QRegularExpression word(QStringLiteral("[A-Za-z\\x{00C0}-\\x{00FF}]{3,}"));
    text.remove(code).replace(markup, QStringLiteral(" ")).remove(keys);
    for (const ParamSpec& spec : parameterSpecs())  // "Lernregel (learner)": the CLI's key
        text.remove(QStringLiteral("(%1)").arg(QString::fromStdString(spec.key)));
    QStringList words;
    for (const auto& match : word.globalMatch(text))
        words << match.captured(0).toLower();
    return words;
}

/// Every text `window` shows or offers: titles, labels, buttons, items, headers and cells, tool
/// tips, chart titles, axes and legends, menus and their actions. Hidden widgets too: a folded
/// dock or a tab behind another is one click away.
QStringList textsOf(QWidget* window) {
    QStringList texts{window->windowTitle(), window->toolTip()};
    QList<QWidget*> widgets = window->findChildren<QWidget*>();
    for (QWidget* w : widgets) {
        texts << w->toolTip() << w->whatsThis();
        if (auto* label = qobject_cast<QLabel*>(w))
            texts << label->text();
        if (auto* button = qobject_cast<QAbstractButton*>(w))
            texts << button->text();
        if (auto* box = qobject_cast<QGroupBox*>(w))
            texts << box->title();
        if (auto* dock = qobject_cast<QDockWidget*>(w))
            texts << dock->windowTitle();
        if (auto* menu = qobject_cast<QMenu*>(w))
            texts << menu->title();
        if (auto* tabs = qobject_cast<QTabBar*>(w))
            for (int i = 0; i < tabs->count(); ++i)
                texts << tabs->tabText(i) << tabs->tabToolTip(i);
        if (auto* combo = qobject_cast<QComboBox*>(w)) {
            texts << combo->placeholderText();
            for (int i = 0; i < combo->count(); ++i)
                texts << combo->itemText(i) << combo->itemData(i, Qt::ToolTipRole).toString();
        }
        if (auto* line = qobject_cast<QLineEdit*>(w))
            texts << line->placeholderText();
        if (auto* edit = qobject_cast<QTextEdit*>(w))
            texts << edit->toPlainText();
        if (auto* view = qobject_cast<QAbstractItemView*>(w); view && view->model()) {
            const QAbstractItemModel* model = view->model();
            for (int c = 0; c < model->columnCount(); ++c)
                texts << model->headerData(c, Qt::Horizontal).toString()
                      << model->headerData(c, Qt::Horizontal, Qt::ToolTipRole).toString();
            for (int r = 0; r < model->rowCount(); ++r) {
                texts << model->headerData(r, Qt::Vertical).toString();
                for (int c = 0; c < model->columnCount(); ++c)
                    texts << model->index(r, c).data().toString()
                          << model->index(r, c).data(Qt::ToolTipRole).toString();
            }
        }
        if (auto* chartView = qobject_cast<QChartView*>(w); chartView && chartView->chart()) {
            QChart* chart = chartView->chart();
            texts << chart->title();
            for (QAbstractAxis* axis : chart->axes())
                texts << axis->titleText();
            for (QLegendMarker* marker : chart->legend()->markers())
                texts << marker->label();
        }
    }
    for (QAction* action : window->findChildren<QAction*>())
        texts << action->text() << action->toolTip() << action->iconText();
    texts.removeAll(QString());
    return texts;
}

/// Runs `trigger`, which opens a modal dialog and waits for it; reads the dialog's texts and
/// closes it (within the watchdog's grace), then returns the texts.
QStringList textsOfDialogOpenedBy(const std::function<void()>& trigger) {
    QStringList texts;
    QTimer poll;
    poll.setInterval(50);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        QWidget* dialog = QApplication::activeModalWidget();
        if (!dialog)
            return;
        texts = textsOf(dialog);
        if (auto* box = qobject_cast<QMessageBox*>(dialog))
            texts << box->text() << box->informativeText();
        poll.stop();
        dialog->close();
    });
    poll.start();
    trigger();
    return texts;
}

}  // namespace

class TranslationTest : public QObject {
    Q_OBJECT
  private:
    QList<Message> german_;
    QSet<QString> englishOnlyWords_;
    mutable QSet<QString> reported_;  ///< each English text once, where it is first seen

    /// The texts among `texts` that contain an English-only word, each with that word.
    QStringList englishIn(const QStringList& texts, const QString& where,
                          const QStringList& dataShown = {}) const {
        QStringList found;
        for (QString text : texts) {
            for (const QString& data : dataShown)  // a maze's own name is the user's, not ours
                text.replace(data, QStringLiteral(" "));
            for (const QString& w : wordsOf(text))
                if (englishOnlyWords_.contains(w) && !reported_.contains(text)) {
                    reported_.insert(text);
                    found << QStringLiteral("%1: \"%2\" in \"%3\"").arg(where, w, text.left(160));
                    break;
                }
        }
        found.removeDuplicates();
        return found;
    }

  private slots:
    void initTestCase() {
        german_ = readCatalogue(QStringLiteral(QNAV_TRANSLATIONS_DIR "/qnav_de.ts"));
        QVERIFY2(german_.size() > 400, "the German catalogue is missing or nearly empty");
        QSet<QString> english, germanWords;
        for (const Message& m : german_) {
            for (const QString& w : wordsOf(m.source))
                english.insert(w);
            for (const QString& t : m.translations)
                for (const QString& w : wordsOf(t))
                    germanWords.insert(w);
        }
        englishOnlyWords_ = english - germanWords;
        // Words QNav's English uses that German shares ("Episode", "Start") are not evidence;
        // "the", "and", "step" are.
        QVERIFY(englishOnlyWords_.contains("the"));
        QVERIFY(!englishOnlyWords_.contains("episode"));
        const LanguageChoice choice = installLanguage(QLocale(QLocale::German, QLocale::Germany));
        QVERIFY2(choice.qnavCatalogue, "QNav's German catalogue did not load from :/i18n");
        QVERIFY2(choice.qtCatalogue, "Qt's German catalogue (qt6-translations-l10n) did not load");
        QCOMPARE(translatedLanguages(), QStringList{"de"});
    }

    void theGermanCatalogueIsCompleteAndKeepsPlaceholders() {
        QStringList problems;
        for (const Message& m : german_) {
            const QString where = m.context + ": \"" + m.source.left(60) + "\"";
            if (m.unfinished || m.translations.contains(QString()))
                problems << where + " is not translated";
            for (const QString& t : m.translations)
                if (placeholders(t) != placeholders(m.source) &&
                    !(m.source.contains("%n") && !t.contains("%n") &&
                      placeholders(QString(m.source).remove("%n")) == placeholders(t)))
                    problems << where + " changes its placeholders: \"" + t + "\"";
            // An accelerator stays one accelerator ("&Datei"), so the menu keeps a key.
            static const QRegularExpression accelerator(QStringLiteral("&(?![a-z]+;|&)\\w"));
            if (m.source.contains(accelerator) != m.translations.front().contains(accelerator))
                problems << where + " loses or gains its & accelerator";
        }
        QVERIFY2(problems.isEmpty(), qPrintable(problems.mid(0, 20).join('\n')));
    }

    void theWindowInGermanShowsNoEnglish() {
        MainWindow window;
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                         OnFailure::Quiet));
        window.controller()->resetLearning();
        window.resize(1366, 768);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QStringList mazeName{QString::fromStdString(window.controller()->maze().name)};
        QStringList found = englishIn(textsOf(&window), "at start", mazeName);

        window.controller()->runSteps(40);
        window.presenter()->refreshAll();
        QCoreApplication::processEvents();
        found << englishIn(textsOf(&window), "after 40 steps", mazeName);
        // A number in the window follows the locale: "0,90", not "0.90".
        QVERIFY2(window.findChild<QLabel*>("statusText")->text().contains(','),
                 qPrintable(window.findChild<QLabel*>("statusText")->text()));

        // Replaying a step: the status bar, This step and the timeline say so.
        QTest::keyClick(&window, Qt::Key_Left);
        QCoreApplication::processEvents();
        found << englishIn(textsOf(&window), "replaying", mazeName);
        QTest::keyClick(&window, Qt::Key_Right);

        // Edit mode: the editor's docks, tools and problems list.
        window.mazeEditor()->setEditMode(true);
        QCoreApplication::processEvents();
        found << englishIn(textsOf(&window), "edit mode", mazeName);
        window.mazeEditor()->setEditMode(false);

        // The dialogs a teacher opens from the menus.
        for (const QString& name : {QStringLiteral("Tastenkürzel"), QStringLiteral("Über QNav")}) {
            QAction* action = testing::actionNamed(&window, name);
            QVERIFY2(action, qPrintable("no Help action \"" + name + "\" in German"));
            const QStringList texts = textsOfDialogOpenedBy([action] { action->trigger(); });
            QVERIFY2(texts.size() > 2, qPrintable(name + " opened no dialog"));
            found << englishIn(texts, name);
        }
        const QStringList templateTexts =
            textsOfDialogOpenedBy([&window] { window.mazeEditor()->newFromTemplate(); });
        QVERIFY2(templateTexts.size() > 10, "New from template opened no dialog");
        found << englishIn(templateTexts, "template dialog");
        if (QAction* sweep = window.findChild<QAction*>("parameterSweep")) {
            sweep->trigger();
            QCoreApplication::processEvents();
            for (QWidget* top : QApplication::topLevelWidgets())
                if (top != &window && top->isVisible() && qobject_cast<QDialog*>(top)) {
                    found << englishIn(textsOf(top), "parameter sweep");
                    top->close();
                }
        } else {
            QFAIL("no Experiments > Parameter sweep action");
        }
        found.removeDuplicates();
        QVERIFY2(found.isEmpty(), qPrintable(QString("%1 English texts in the German window:\n%2")
                                                 .arg(found.size())
                                                 .arg(found.mid(0, 80).join('\n'))));
    }

    void aLanguageIsNamedByItsCode() {
        QCOMPARE(localeNamed("de")->language(), QLocale::German);
        QCOMPARE(localeNamed("de_AT")->territory(), QLocale::Austria);
        QCOMPARE(localeNamed("en")->language(), QLocale::English);
        QVERIFY(!localeNamed("xx"));
        QVERIFY(!localeNamed(""));
    }

    // Last: it leaves English installed. English needs no catalogue but its plural forms.
    void englishCountsInTheSingularAndThePlural() {
        installLanguage(QLocale(QLocale::English, QLocale::UnitedKingdom));
        const char* text = "the maze has %n error(s): %1";
        QCOMPARE(QCoreApplication::translate("qnav::MazeEditor", text, nullptr, 1),
                 QString("the maze has 1 error: %1"));
        QCOMPARE(QCoreApplication::translate("qnav::MazeEditor", text, nullptr, 3),
                 QString("the maze has 3 errors: %1"));
        QCOMPARE(QLocale().toString(0.25), QString("0.25"));
        installLanguage(QLocale(QLocale::German));
        QCOMPARE(QCoreApplication::translate("qnav::MazeEditor", text, nullptr, 1),
                 QString("das Labyrinth hat 1 Fehler: %1"));
        QCOMPARE(QLocale().toString(0.25), QString("0,25"));
        QCOMPARE(QLocale().toString(1200), QString("1200"));  // no group separator in the GUI
        // The C locale (no LANG): English, with its plural forms too.
        installLanguage(QLocale::c());
        QCOMPARE(QCoreApplication::translate("qnav::MazeEditor", text, nullptr, 1),
                 QString("the maze has 1 error: %1"));
        installLanguage(QLocale(QLocale::English));
    }
};

QTEST_MAIN(TranslationTest)
#include "TranslationTest.moc"
