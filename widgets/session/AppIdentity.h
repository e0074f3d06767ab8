#pragma once
// The names QSettings files QNav's settings under (~/.config/QNav/QNav.conf): set by the GUI's
// main and by every widget test (tests/widgets/SettingsIsolation.cpp), so that both use the same
// keys in the same file and no setting lands under "Unknown Organization".

#include <QCoreApplication>
#include <QString>

namespace qnav {

inline const QString& organizationName() {
    static const QString name = QStringLiteral("QNav");
    return name;
}
inline const QString& applicationName() {
    static const QString name = QStringLiteral("QNav");
    return name;
}

/// Sets the organization and application names (may be called before the application exists).
inline void setApplicationIdentity() {
    QCoreApplication::setOrganizationName(organizationName());
    QCoreApplication::setApplicationName(applicationName());
}

}  // namespace qnav
