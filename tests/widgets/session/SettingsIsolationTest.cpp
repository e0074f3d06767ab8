// The suite leaves the user's settings alone: widget tests carry QNav's names and Qt's
// standard-paths test mode (tests/widgets/SettingsIsolation.cpp), and CTest runs them with a
// HOME of their own (tests/CMakeLists.txt).
#include "widgets/session/AppIdentity.h"

#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QtTest>

#include <pwd.h>
#include <unistd.h>

class SettingsIsolationTest : public QObject {
    Q_OBJECT
    /// The user's real home, from the password database (HOME may have been replaced).
    static QString realHome() {
        const passwd* user = ::getpwuid(::getuid());
        return user != nullptr ? QString::fromLocal8Bit(user->pw_dir) : QString();
    }
  private slots:
    void theSettingsCarryQnavsNames() {
        QCOMPARE(QCoreApplication::organizationName(), qnav::organizationName());
        QCOMPARE(QCoreApplication::applicationName(), qnav::applicationName());
        QVERIFY(!QSettings().fileName().contains("Unknown Organization"));
        QVERIFY(QSettings().fileName().endsWith("/QNav/QNav.conf"));
    }

    void theSettingsFileIsNotTheUsersReal() {
        QVERIFY(QStandardPaths::isTestModeEnabled());
        const QString file = QSettings().fileName();
        QCOMPARE(file, QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation) +
                           "/QNav/QNav.conf");
        QVERIFY2(!file.startsWith(realHome() + "/.config/"), qPrintable(file));
        const QString real = realHome() + "/.config/QNav/QNav.conf";
        const QDateTime before = QFileInfo(real).lastModified();
        {
            QSettings settings;
            settings.setValue("settingsIsolationTest", 42);
            settings.sync();
            QCOMPARE(settings.status(), QSettings::NoError);
        }
        QVERIFY(QFileInfo::exists(file));
        QCOMPARE(QFileInfo(real).lastModified(), before);
        QSettings().remove("settingsIsolationTest");
    }

    void underCTestEverythingIsInTheBuildTree() {
        // Each widget test has a home of its own under the test home (tests/CMakeLists.txt).
        if (!qEnvironmentVariable("HOME").startsWith(QNAV_TEST_HOME "/"))
            QSKIP("run outside CTest: HOME is not under the test home");
        QVERIFY(QSettings().fileName().startsWith(QNAV_TEST_HOME "/"));
        QVERIFY(qEnvironmentVariable("XDG_CONFIG_HOME").startsWith(QNAV_TEST_HOME "/"));
        QVERIFY(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)
                    .startsWith(QNAV_TEST_HOME "/"));
    }
};

QTEST_MAIN(SettingsIsolationTest)
#include "SettingsIsolationTest.moc"
